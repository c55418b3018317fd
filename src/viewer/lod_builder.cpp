#include "viewer/lod_builder.h"

#include <chrono>

#include "mesh/mesh_optimize.h"

namespace qv {

void LodBuilder::start(std::shared_ptr<MeshData> mesh) {
  cancel();
  cancel_ = std::make_shared<std::atomic<bool>>(false);  // the old worker may still hold its own flag
  auto flag = cancel_;
  future_ = std::async(std::launch::async, [mesh = std::move(mesh), flag]() mutable {
    InteractionMesh out;
    if (flag->load()) return out;
    optimize_for_drawing(*mesh);
    out.levels = build_lod_levels(*mesh, {200000, 50000, 12500}, flag.get());
    if (!flag->load()) out.mesh = std::move(mesh);
    return out;
  });
}

void LodBuilder::cancel() {
  if (!future_.valid()) return;
  cancel_->store(true);
  future_.wait();
  future_ = {};
}

std::optional<InteractionMesh> LodBuilder::poll() {
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  return wait();
}

std::optional<InteractionMesh> LodBuilder::wait() {
  if (!future_.valid()) return std::nullopt;
  InteractionMesh result = future_.get();
  future_ = {};
  return result;
}

}  // namespace qv
