// lens4d apply and lens4d info: reuse a deformation on another volume; print a volume's grid.
#include "lens4d_cli.h"
#include "lens4d_output.h"

#include <CGAL_Lens4D/volume_lens.h>

#include <iostream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace lens4d {

namespace {

const char* kApplyUsage = R"(usage:
  lens4d apply DEFORMATION INPUT -o OUTPUT [options]   resample INPUT (a volume on the grid the
      deformation was made on, e.g. its labels) through DEFORMATION (deformation.l4d of
      `lens4d magnify`, binary or text)
  lens4d info INPUT                                    print a volume's grid and value range

apply options (unit; default):
)";

/// `lens4d apply`: the output, the interpolation, the reader's limits.
struct Apply_request : Lens_request {};

const std::vector<Option<Apply_request>>& apply_options() {
  using R = Apply_request;
  static const std::vector<Option<R>> options = {
      shared_option<R>("-o",
                       "the output volume file (required); an existing file is refused "
                       "unless --overwrite",
                       "OUTPUT"),
      shared_option<R>("--overwrite", "replace an existing OUTPUT whole"),
      core_parameter<R>("interpolation"),
      shared_option<R>("--max-memory"),
      shared_option<R>("--allow-external-data"),
  };
  return options;
}

} // namespace

const char* apply_help() {
  static const std::string help = kApplyUsage + options_help(apply_options());
  return help.c_str();
}

int run_info(const std::vector<std::string>& args) {
  Lens_request none; // info has no option: anything starting with '-' is an unknown option
  const Command_line line = read_command_line(std::vector<Option<Lens_request>>(), none, args);
  if (!line.unknown.empty()) throw Usage_error("unknown option " + line.unknown);
  if (line.positionals.size() != 1) throw Usage_error("info needs exactly one INPUT");
  const std::string& input = line.positionals[0];
  if (input.empty()) throw Usage_error("INPUT is empty ('')");
  const L4::Volume_3 v = L4::read_volume(input);
  const auto range = v.value_range();
  std::cout << input << "\n  dims " << v.dims[0] << " x " << v.dims[1] << " x " << v.dims[2]
            << "\n  spacing " << v.spacing[0] << " x " << v.spacing[1] << " x " << v.spacing[2]
            << " mm\n  type " << L4::voxel_type_name(v.type)
            << (v.is_label_image ? " (labels)" : "") << "\n  values [" << range.first << ", "
            << range.second << "]\n  voxel_to_world\n"
            << v.voxel_to_world << "\n";
  return 0;
}

// The arguments through CLI11 (read_command_line, lens4d_cli.cpp).
int run_apply(const std::vector<std::string>& args) {
  Apply_request a;
  const Command_line line = read_command_line(apply_options(), a, args);
  if (!line.unknown.empty()) throw Usage_error("unknown option " + line.unknown);
  const std::vector<std::string>& pos = line.positionals;
  const std::string& out = a.outdir;
  const L4::Interpolation interp = a.library.interpolation;
  const L4::Volume_read_limits& limits = a.read_limits;
  if (pos.size() != 2 || !a.outdir_given)
    throw Usage_error("apply needs DEFORMATION INPUT -o OUTPUT");
  for (const std::string& p : pos)
    if (p.empty()) throw Usage_error("apply: an empty path ('') for DEFORMATION or INPUT");
  // checked and locked before reading: OUTPUT is neither input, written whole or not at all
  Output_folder folder(out, a.overwrite, pos, true);
  Progress progress(true);
  set_stage("reading the deformation and the volume");
  const L4::Deformation_3 d =
      L4::read_deformation(pos[0], P::maximum_memory(limits.maximum_memory));
  const L4::Volume_3 v = L4::read_volume(pos[1], limits);
  progress.stage("read");
  set_stage("resampling");
  L4::Resampling_statistics st;
  const L4::Volume_3 r = L4::resample_volume(
      v, d, P::interpolation(interp).background_value(0.0).resampling_statistics(&st));
  progress.stage("resample", std::to_string(st.outside_voxels) + " voxels outside every cell");
  if (st.outside_voxels == r.number_of_voxels())
    throw L4::Error(L4::Error_code::MALFORMED_FILE,
                    "deformation '" + pos[0] + "': no voxel of '" + pos[1] +
                        "' lies in one of its cells (degenerate cells or another grid)");
  set_stage("writing the output");
  L4::write_volume(r, folder.file(folder.name()), L4::Out_of_range_policy::CLAMP);
  check_test_failure_hook(1);
  folder.commit();
  progress.stage("write", out);
  return 0;
}

} // namespace lens4d
