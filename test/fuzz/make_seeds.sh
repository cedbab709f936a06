#!/bin/sh
# Makes the seed corpora of the fuzzers in OUT/<fuzzer>/ (issue 14): headers of the real files
# of DATA.md (mricron-data's ch2, libcgal-demo's meshes and skull_2.9.inr), each made small
# (dims patched to a few voxels so a seed reads completely), and small text files written
# here. Nothing is committed; a missing data package only leaves that corpus smaller.
set -eu
OUT=${1:?usage: make_seeds.sh OUTDIR}
mkdir -p "$OUT"/fuzz_nifti "$OUT"/fuzz_inr "$OUT"/fuzz_nrrd "$OUT"/fuzz_nhdr \
  "$OUT"/fuzz_deformation "$OUT"/fuzz_deformation_binary "$OUT"/fuzz_medit \
  "$OUT"/fuzz_surface_off "$OUT"/fuzz_surface_obj "$OUT"/fuzz_surface_ply "$OUT"/fuzz_surface_stl
TEMPLATES=/usr/share/mricron/templates
CGAL_DATA=/usr/share/doc/libcgal-dev/data.tar.gz

# NIfTI-1: the header of ch2 and aal with dims patched to 4x3x2 (uint8 data follows), and a
# NIfTI-2 file made from the same fields.
for name in ch2 aal; do
  if [ -f "$TEMPLATES/$name.nii.gz" ]; then
    zcat "$TEMPLATES/$name.nii.gz" | head -c 352 > "$OUT/fuzz_nifti/$name.hdr.tmp" || true
    python3 - "$OUT/fuzz_nifti/$name.hdr.tmp" "$OUT/fuzz_nifti/$name" <<'PY'
import struct, sys
h = bytearray(open(sys.argv[1], 'rb').read())
struct.pack_into('<8h', h, 40, 3, 4, 3, 2, 1, 1, 1, 1)
open(sys.argv[2] + '_small.nii', 'wb').write(bytes(h) + bytes(range(24)))
# NIfTI-2 with the same dims: sizeof_hdr 540, magic n+2, 64-bit dims and doubles
n2 = bytearray(544)
struct.pack_into('<i8s', n2, 0, 540, b'n+2\0\r\n\x1a\n')
struct.pack_into('<hh', n2, 12, 2, 8)                        # datatype uint8, bitpix
struct.pack_into('<8q', n2, 16, 3, 4, 3, 2, 1, 1, 1, 1)      # dim
struct.pack_into('<8d', n2, 104, 1, 1, 1, 1, 1, 1, 1, 1)     # pixdim
struct.pack_into('<q', n2, 168, 544)                         # vox_offset
struct.pack_into('<dd', n2, 176, 1.0, 0.0)                   # scl_slope, scl_inter
open(sys.argv[2] + '_small_v2.nii', 'wb').write(bytes(n2) + bytes(range(24)))
PY
    rm -f "$OUT/fuzz_nifti/$name.hdr.tmp"
  fi
done

# INR: the header of skull_2.9.inr (float, 64^3) with dims patched to 2x2x2.
if [ -f "$CGAL_DATA" ]; then
  tmp=$(mktemp -d)
  tar xzf "$CGAL_DATA" -C "$tmp" data/images/skull_2.9.inr data/meshes/elephant.off \
    data/meshes/sphere.off 2>/dev/null || true
  if [ -f "$tmp/data/images/skull_2.9.inr" ]; then
    head -c 256 "$tmp/data/images/skull_2.9.inr" | sed 's/XDIM=64/XDIM=2/; s/YDIM=64/YDIM=2/;
      s/ZDIM=64/ZDIM=2/' > "$OUT/fuzz_inr/skull_small.inr"
    head -c 32 /dev/zero >> "$OUT/fuzz_inr/skull_small.inr"
  fi
  for m in elephant sphere; do
    if [ -f "$tmp/data/meshes/$m.off" ]; then
      cp "$tmp/data/meshes/$m.off" "$OUT/fuzz_surface_off/$m.off"
    fi
  done
  rm -rf "$tmp"
fi
{ printf '#INRIMAGE-4#{\nXDIM=2\nYDIM=2\nZDIM=1\nVDIM=1\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n'
  printf 'SCALE=2**0\nCPU=decm\nVX=1\nVY=1\nVZ=1\n'; } > "$OUT/fuzz_inr/h.tmp"
size=$(wc -c < "$OUT/fuzz_inr/h.tmp")
{ cat "$OUT/fuzz_inr/h.tmp"; head -c $((252 - size)) /dev/zero | tr '\000' '\n'; printf '##}\n'
  printf '\001\002\003\004'; } > "$OUT/fuzz_inr/small_uint8.inr"
rm -f "$OUT/fuzz_inr/h.tmp"

# NRRD: attached and detached headers (the fuzzer writes d.raw, 64 bytes, beside .nhdr).
printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n\001\002\003\004\005\006\007\010' \
  > "$OUT/fuzz_nrrd/uchar.nrrd"
printf 'NRRD0005\n# a comment\ntype: float\ndimension: 3\nspace: left-posterior-superior\nsizes: 2 1 1\nspace directions: (1,0,0) (0,2,0) (0,0,3)\nspace origin: (1,2,3)\nendian: little\nencoding: raw\nkey:=value\n\n\000\000\200\077\000\000\000\100' \
  > "$OUT/fuzz_nrrd/float_lps.nrrd"
printf 'NRRD0004\ntype: short\ndimension: 3\nsizes: 2 1 1\nspacings: 1 1 1\nencoding: ascii\n\n1 2\n' \
  > "$OUT/fuzz_nrrd/ascii.nrrd"
printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 4 4\nencoding: raw\ndata file: d.raw\n' \
  > "$OUT/fuzz_nhdr/detached.nhdr"
printf 'NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 2 2\nendian: big\nbyte skip: 16\nencoding: raw\ndata file: LIST\nd.raw\n' \
  > "$OUT/fuzz_nhdr/list.nhdr"

# Text deformation (two cells of one tetrahedron each) and Medit meshes.
printf 'CGAL_Lens4D deformation 1\ndims 2 2 2\nvoxel_to_world 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nvertices 4\n0 0 0 0 0 0\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\ncells 1 1\n0 1 2 3 0.5 1.5\nend\n' \
  > "$OUT/fuzz_deformation/one_cell.txt"
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 4 7\nTriangles\n1\n1 2 3 0\nEnd\n' \
  > "$OUT/fuzz_medit/one_tet.mesh"

# Binary deformation: the bytes between the magic and the checksum (fuzz_deformation_binary
# adds both): version 1, no cell data, dims 2 2 2, identity matrix, 4 vertices, 1 cell.
python3 - "$OUT/fuzz_deformation_binary/one_cell.bin" <<'PY'
import struct, sys
b = struct.pack('<II3I', 1, 0, 2, 2, 2)
b += struct.pack('<16d', *[1.0 if i % 5 == 0 else 0.0 for i in range(16)])
b += struct.pack('<QQ', 4, 1)
for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
    b += struct.pack('<6d', *(p + p))
b += struct.pack('<4I', 0, 1, 2, 3)
open(sys.argv[1], 'wb').write(b)
PY

# Surfaces, one corpus per format.
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > "$OUT/fuzz_surface_off/tet.off"
printf 'COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 10 20 30\n' > "$OUT/fuzz_surface_off/colour.off"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\nf 1 3 2\nf 1/1/1 2/1/1 4/1/1\nf 2 3 4\nf -4 -1 -2\n' > "$OUT/fuzz_surface_obj/tet.obj"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$OUT/fuzz_surface_ply/tri.ply"
python3 - "$OUT/fuzz_surface_ply/tri_binary.ply" "$OUT/fuzz_surface_stl/tri_binary.stl" <<'PY'
import struct, sys
h = b'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
open(sys.argv[1], 'wb').write(h + struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack('<B3i', 3, 0, 1, 2))
s = b'binary stl'.ljust(80, b' ') + struct.pack('<I', 1) + struct.pack('<12fH', 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
open(sys.argv[2], 'wb').write(s)
PY
printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' > "$OUT/fuzz_surface_stl/tri.stl"
