#include "hosts/panel_cache.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string_view>

#include <imgui_impl_opengl3.h>

namespace qv {
namespace {

std::uint64_t hash_bytes(const void* data, std::size_t bytes, std::uint64_t seed) {
  const std::uint64_t h = std::hash<std::string_view>{}(std::string_view(static_cast<const char*>(data), bytes));
  return seed ^ (h + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2));
}

// Everything a list draws: its vertices, indices and commands (clip, texture, ranges).
std::uint64_t hash_list(const ImDrawList& list) {
  std::uint64_t h = hash_bytes(list.VtxBuffer.Data, sizeof(ImDrawVert) * std::size_t(list.VtxBuffer.Size), 1);
  h = hash_bytes(list.IdxBuffer.Data, sizeof(ImDrawIdx) * std::size_t(list.IdxBuffer.Size), h);
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    const float clip[4] = {cmd.ClipRect.x, cmd.ClipRect.y, cmd.ClipRect.z, cmd.ClipRect.w};
    const std::uintptr_t fields[5] = {reinterpret_cast<std::uintptr_t>(cmd.TextureId), cmd.VtxOffset, cmd.IdxOffset,
                                      cmd.ElemCount, reinterpret_cast<std::uintptr_t>(cmd.UserCallback)};
    h = hash_bytes(clip, sizeof clip, h);
    h = hash_bytes(fields, sizeof fields, h);
  }
  return h;
}

PanelCache::Rect bounds_of(const ImDrawList& list, ImVec2 origin, ImVec2 scale, int width, int height) {
  PanelCache::Rect r{width, height, 0, 0};
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    if (cmd.ElemCount == 0) continue;
    r.x0 = std::min(r.x0, static_cast<int>(std::floor((cmd.ClipRect.x - origin.x) * scale.x)));
    r.y0 = std::min(r.y0, static_cast<int>(std::floor((cmd.ClipRect.y - origin.y) * scale.y)));
    r.x1 = std::max(r.x1, static_cast<int>(std::ceil((cmd.ClipRect.z - origin.x) * scale.x)));
    r.y1 = std::max(r.y1, static_cast<int>(std::ceil((cmd.ClipRect.w - origin.y) * scale.y)));
  }
  // Lists with a clip rectangle of the whole display (the foreground list's labels) draw only where
  // their vertices are.
  ImVec2 low(1e30f, 1e30f), high(-1e30f, -1e30f);
  for (const ImDrawVert& v : list.VtxBuffer) {
    low = ImVec2(std::min(low.x, v.pos.x), std::min(low.y, v.pos.y));
    high = ImVec2(std::max(high.x, v.pos.x), std::max(high.y, v.pos.y));
  }
  r.x0 = std::max(r.x0, static_cast<int>(std::floor((low.x - origin.x) * scale.x)) - 1);
  r.y0 = std::max(r.y0, static_cast<int>(std::floor((low.y - origin.y) * scale.y)) - 1);
  r.x1 = std::min(r.x1, static_cast<int>(std::ceil((high.x - origin.x) * scale.x)) + 1);
  r.y1 = std::min(r.y1, static_cast<int>(std::ceil((high.y - origin.y) * scale.y)) + 1);
  r.x0 = std::clamp(r.x0, 0, width), r.x1 = std::clamp(r.x1, 0, width);
  r.y0 = std::clamp(r.y0, 0, height), r.y1 = std::clamp(r.y1, 0, height);
  return r.empty() ? PanelCache::Rect{} : r;
}

bool touch(const PanelCache::Rect& a, const PanelCache::Rect& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

PanelCache::Rect join(const PanelCache::Rect& a, const PanelCache::Rect& b) {
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

}  // namespace

Expected<void> PanelCache::init() { return layer_.init(); }

void PanelCache::merge(std::vector<Rect>& rects, std::size_t limit) {
  rects.erase(std::remove_if(rects.begin(), rects.end(), [](const Rect& r) { return r.empty(); }), rects.end());
  // Joining two can make the result touch a third: repeat until nothing touches.
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < rects.size() && !joined; ++i)
      for (std::size_t j = i + 1; j < rects.size(); ++j)
        if (touch(rects[i], rects[j])) {
          rects[i] = join(rects[i], rects[j]);
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          joined = true;
          break;
        }
  }
  if (rects.size() > limit) {
    Rect all = rects.front();
    for (const Rect& r : rects) all = join(all, r);
    rects.assign(1, all);
  }
}

void PanelCache::draw(ImDrawData* data) {
  redrawn_pixels_ = 0;
  if (!data) return;
  const int width = static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x);
  const int height = static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y);
  if (width <= 0 || height <= 0) return;
  const ImVec2 origin = data->DisplayPos, scale = data->FramebufferScale;

  current_.clear();
  for (int i = 0; i < data->CmdListsCount; ++i) {
    const ImDrawList& list = *data->CmdLists[i];
    current_.push_back({&list, hash_list(list), bounds_of(list, origin, scale, width, height)});
  }

  const bool reallocated = layer_.begin_update({width, height});
  dirty_.clear();
  const bool same_lists =
      current_.size() == previous_.size() &&
      std::equal(current_.begin(), current_.end(), previous_.begin(),
                 [](const ListState& a, const ListState& b) { return a.list == b.list; });
  if (reallocated || !same_lists || origin.x != previous_origin_.x || origin.y != previous_origin_.y ||
      scale.x != previous_scale_.x || scale.y != previous_scale_.y) {
    // Windows appeared, vanished or changed order (a popup, a tooltip): all of it again.
    dirty_.push_back({0, 0, width, height});
  } else {
    for (std::size_t i = 0; i < current_.size(); ++i)
      if (current_[i].hash != previous_[i].hash) {
        dirty_.push_back(previous_[i].bounds);  // where it was
        dirty_.push_back(current_[i].bounds);   // and where it is now
      }
    merge(dirty_);
  }
  for (const Rect& r : dirty_) {
    layer_.clear({r.x0, height - r.y1, r.x1 - r.x0, r.y1 - r.y0});
    redraw(data, r);
    redrawn_pixels_ += r.area();
  }
  layer_.end_update();

  covered_.clear();
  for (const ListState& s : current_) covered_.push_back(s.bounds);
  merge(covered_);
  gl_rects_.clear();
  for (const Rect& r : covered_) gl_rects_.push_back({r.x0, height - r.y1, r.x1 - r.x0, r.y1 - r.y0});
  layer_.composite(gl_rects_);

  std::swap(previous_, current_);
  previous_origin_ = origin;
  previous_scale_ = scale;
}

void PanelCache::redraw(ImDrawData* data, const Rect& rect) {
  // The rectangle in ImGui's coordinates; its edges are whole framebuffer pixels, so the backend's scissor
  // boxes (truncated to int) end exactly on them.
  const ImVec2 origin = data->DisplayPos, scale = data->FramebufferScale;
  const ImVec4 limit(origin.x + static_cast<float>(rect.x0) / scale.x, origin.y + static_cast<float>(rect.y0) / scale.y,
                     origin.x + static_cast<float>(rect.x1) / scale.x, origin.y + static_cast<float>(rect.y1) / scale.y);
  clips_.clear();
  for (int i = 0; i < data->CmdListsCount; ++i)
    for (ImDrawCmd& cmd : data->CmdLists[i]->CmdBuffer) {
      clips_.push_back(cmd.ClipRect);
      cmd.ClipRect = ImVec4(std::max(cmd.ClipRect.x, limit.x), std::max(cmd.ClipRect.y, limit.y),
                            std::min(cmd.ClipRect.z, limit.z), std::min(cmd.ClipRect.w, limit.w));
    }
  ImGui_ImplOpenGL3_RenderDrawData(data);
  std::size_t k = 0;
  for (int i = 0; i < data->CmdListsCount; ++i)
    for (ImDrawCmd& cmd : data->CmdLists[i]->CmdBuffer) cmd.ClipRect = clips_[k++];
}

}  // namespace qv
