#include "viewer/lod_builder.h"

#include <chrono>

namespace qv {

void LodBuilder::start(std::shared_ptr<const MeshData> mesh) {
  cancel();
  cancel_ = std::make_shared<std::atomic<bool>>(false);  // the old worker may still hold its own flag
  auto flag = cancel_;
  future_ = std::async(std::launch::async, [mesh = std::move(mesh), flag] {
    return build_lod_levels(*mesh, {200000, 50000}, flag.get());
  });
}

void LodBuilder::cancel() {
  if (!future_.valid()) return;
  cancel_->store(true);
  future_.wait();
  future_ = {};
}

std::optional<LodSet> LodBuilder::poll() {
  if (!future_.valid() || future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  return wait();
}

std::optional<LodSet> LodBuilder::wait() {
  if (!future_.valid()) return std::nullopt;
  LodSet set = future_.get();
  future_ = {};
  return set;
}

}  // namespace qv
