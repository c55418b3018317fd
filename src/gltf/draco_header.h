// draco_header.h: the counts a Draco mesh stream declares, read before libdraco decodes anything. libdraco
// sizes its tables from these counts before it reads the data behind them (a 2.7 MB stream declaring
// 10^8 faces cost 1.24 GB and 9 s before it failed), so the caller checks them first: against the
// accessors, the caps and the stream's own size. The layout is the Draco bitstream as libdraco 1.5
// reads it (point_cloud_decoder.cc, mesh_sequential_decoder.cc, mesh_edgebreaker_decoder_impl.cc):
// "DRACO", major and minor version, geometry type (1: a triangle mesh), method (0 sequential,
// 1 edgebreaker), u16 flags, the metadata when flag 0x8000 is set (version 1.3 on), then the
// connectivity's counts, as u32 before version 2.0 (2.2 for sequential) and as varints after.
// No tinygltf here.
#pragma once

#include <cstddef>
#include <cstdint>

#include "error/error.h"

namespace qv {

struct DracoCounts {
  bool edgebreaker = false;
  std::uint32_t faces = 0;
  // Sequential: the points the mesh decodes to (exact). Edgebreaker: the vertices its connectivity
  // encodes; the decoded points can be more (one per distinct attribute value where seams split them).
  std::uint32_t vertices = 0;
};

// The counts, or a bad_input error ("not a Draco stream", "a Draco point cloud, not a mesh", "the
// header ends early") without the primitive's name.
Expected<DracoCounts> read_draco_counts(const std::uint8_t* data, std::size_t size);

}  // namespace qv
