// lens4d apply and lens4d info: reuse a deformation on another volume; print a volume's grid.
#include "lens4d_common.h"
#include "lens4d_output.h"

#include <CGAL_Lens4D/volume_lens.h>

#include <iostream>
#include <string>
#include <vector>

namespace L4 = CGAL::Lens4D;
namespace P = CGAL::Lens4D::parameters;

namespace lens4d {

int run_info(const std::vector<std::string>& args) {
  if (args.size() != 1) throw Usage_error("info needs exactly one INPUT");
  if (args[0].empty()) throw Usage_error("INPUT is empty ('')");
  const L4::Volume_3 v = L4::read_volume(args[0]);
  const auto range = v.value_range();
  std::cout << args[0] << "\n  dims " << v.dims[0] << " x " << v.dims[1] << " x " << v.dims[2]
            << "\n  spacing " << v.spacing[0] << " x " << v.spacing[1] << " x " << v.spacing[2]
            << " mm\n  type " << L4::voxel_type_name(v.type)
            << (v.is_label_image ? " (labels)" : "") << "\n  values [" << range.first << ", "
            << range.second << "]\n  voxel_to_world\n"
            << v.voxel_to_world << "\n";
  return 0;
}

int run_apply(const std::vector<std::string>& args) {
  std::vector<std::string> pos;
  std::string out;
  bool out_given = false, overwrite = false;
  L4::Interpolation interp = L4::Interpolation::AUTOMATIC;
  L4::Volume_read_limits limits; // --max-memory, --allow-external-data (issue 14)
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "-o" || args[i] == "--output") {
      if (i + 1 >= args.size()) throw Usage_error(args[i] + " needs a value");
      out = args[++i];
      out_given = true;
    } else if (args[i] == "--overwrite") {
      overwrite = true;
    } else if (args[i] == "--interpolation") {
      if (i + 1 >= args.size()) throw Usage_error("--interpolation needs a value");
      interp = parse_interpolation(args[++i]);
    } else if (args[i] == "--max-memory") {
      if (i + 1 >= args.size()) throw Usage_error("--max-memory needs a value");
      try {
        limits.maximum_memory = L4::parse_memory_size(args[++i]);
      } catch (const L4::Error& e) {
        throw Usage_error(std::string("--max-memory: ") + e.what());
      }
    } else if (args[i] == "--allow-external-data") {
      limits.allow_external_data = true;
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw Usage_error("unknown option " + args[i]);
    } else {
      pos.push_back(args[i]);
    }
  }
  if (pos.size() != 2 || !out_given) throw Usage_error("apply needs DEFORMATION INPUT -o OUTPUT");
  for (const std::string& p : pos)
    if (p.empty()) throw Usage_error("apply: an empty path ('') for DEFORMATION or INPUT");
  // checked and locked before reading: OUTPUT is neither input, written whole or not at all
  Output_folder folder(out, overwrite, pos, true);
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
