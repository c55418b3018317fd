// lod_builder.h: prepares a model for interaction on a worker thread once it is shown, so a big model
// appears as soon as it is loaded and its frames get lighter a moment later: the mesh in meshoptimizer's
// drawing order (mesh/mesh_optimize.h: the same triangles, fewer vertex shader runs) and its simplified
// levels (mesh/mesh_lod.h) made from it. The viewer polls it once per frame and uploads the result; a new
// model cancels the old build.
#pragma once

#include <atomic>
#include <future>
#include <memory>
#include <optional>

#include "mesh/mesh_data.h"
#include "mesh/mesh_lod.h"

namespace qv {

struct InteractionMesh {
  std::shared_ptr<MeshData> mesh;  // reordered for drawing; null when cancelled
  LodSet levels;                   // indices into `mesh`'s vertices
};

class LodBuilder {
 public:
  ~LodBuilder() { cancel(); }
  // Starts from `mesh` (the worker owns it and hands it back reordered), cancelling a build still running.
  void start(std::shared_ptr<MeshData> mesh);
  void cancel();
  bool busy() const { return future_.valid(); }
  // The levels once built; empty while the worker runs or when nothing was started.
  std::optional<InteractionMesh> poll();
  // Blocks until the build is done (headless pictures of interactive frames).
  std::optional<InteractionMesh> wait();

 private:
  std::future<InteractionMesh> future_;
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
};

}  // namespace qv
