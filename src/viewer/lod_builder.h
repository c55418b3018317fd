// lod_builder.h: builds a model's simplified levels (mesh/mesh_lod.h) on a worker thread once it is
// shown, so a big model appears as soon as it is loaded and its interactive frames get lighter a moment
// later. The viewer polls it once per frame; a new model cancels the old build.
#pragma once

#include <atomic>
#include <future>
#include <memory>
#include <optional>

#include "mesh/mesh_data.h"
#include "mesh/mesh_lod.h"

namespace qv {

class LodBuilder {
 public:
  ~LodBuilder() { cancel(); }
  // Starts building from `mesh` (the worker holds it until done), cancelling a build still running.
  void start(std::shared_ptr<const MeshData> mesh);
  void cancel();
  bool busy() const { return future_.valid(); }
  // The levels once built; empty while the worker runs or when nothing was started.
  std::optional<LodSet> poll();
  // Blocks until the build is done (headless pictures of interactive frames).
  std::optional<LodSet> wait();

 private:
  std::future<LodSet> future_;
  std::shared_ptr<std::atomic<bool>> cancel_ = std::make_shared<std::atomic<bool>>(false);
};

}  // namespace qv
