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

// Where a list draws, in framebuffer pixels with GL's origin: its clip rectangles, narrowed to its vertices
// (the background list's labels have the whole display as their clip rectangle).
PixelRect bounds_of(const ImDrawList& list, ImVec2 origin, ImVec2 scale, int width, int height) {
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (const ImDrawCmd& cmd : list.CmdBuffer) {
    if (cmd.ElemCount == 0) continue;
    x0 = std::min(x0, cmd.ClipRect.x), y0 = std::min(y0, cmd.ClipRect.y);
    x1 = std::max(x1, cmd.ClipRect.z), y1 = std::max(y1, cmd.ClipRect.w);
  }
  float vx0 = 1e30f, vy0 = 1e30f, vx1 = -1e30f, vy1 = -1e30f;
  for (const ImDrawVert& v : list.VtxBuffer) {
    vx0 = std::min(vx0, v.pos.x), vy0 = std::min(vy0, v.pos.y);
    vx1 = std::max(vx1, v.pos.x), vy1 = std::max(vy1, v.pos.y);
  }
  // One pixel of margin around the vertices: antialiased fringes reach half a pixel past them.
  const int left = std::clamp(int(std::floor((std::max(x0, vx0 - 1.0f) - origin.x) * scale.x)), 0, width);
  const int top = std::clamp(int(std::floor((std::max(y0, vy0 - 1.0f) - origin.y) * scale.y)), 0, height);
  const int right = std::clamp(int(std::ceil((std::min(x1, vx1 + 1.0f) - origin.x) * scale.x)), 0, width);
  const int bottom = std::clamp(int(std::ceil((std::min(y1, vy1 + 1.0f) - origin.y) * scale.y)), 0, height);
  if (right <= left || bottom <= top) return {};
  return {left, height - bottom, right - left, bottom - top};
}

}  // namespace

Expected<void> PanelCache::init() { return layer_.init(); }

void PanelCache::update(ImDrawData* data) {
  redrawn_pixels_ = 0;
  damage_.clear();
  covered_.clear();
  if (!data) return;
  const int width = static_cast<int>(data->DisplaySize.x * data->FramebufferScale.x);
  const int height = static_cast<int>(data->DisplaySize.y * data->FramebufferScale.y);
  if (width <= 0 || height <= 0) return;
  const ImVec2 origin = data->DisplayPos, scale = data->FramebufferScale;

  current_.clear();
  for (int i = 0; i < data->CmdListsCount; ++i) {
    const ImDrawList& list = *data->CmdLists[i];
    current_.push_back({&list, hash_list(list), bounds_of(list, origin, scale, width, height)});
    covered_.push_back(current_.back().bounds);
  }
  merge_rects(covered_);

  const bool reallocated = layer_.begin_update({width, height});
  const bool same_lists = current_.size() == previous_.size() &&
                          std::equal(current_.begin(), current_.end(), previous_.begin(),
                                     [](const ListState& a, const ListState& b) { return a.list == b.list; });
  if (reallocated || !same_lists || origin.x != previous_origin_.x || origin.y != previous_origin_.y ||
      scale.x != previous_scale_.x || scale.y != previous_scale_.y) {
    // Windows appeared, vanished or changed order (a popup, a tooltip): all of it again.
    damage_.push_back({0, 0, width, height});
  } else {
    for (std::size_t i = 0; i < current_.size(); ++i)
      if (current_[i].hash != previous_[i].hash) {
        damage_.push_back(previous_[i].bounds);  // where it was
        damage_.push_back(current_[i].bounds);   // and where it is now
      }
    merge_rects(damage_);
  }
  for (const PixelRect& r : damage_) {
    layer_.clear(r);
    redraw(data, r, height);
    redrawn_pixels_ += static_cast<long long>(r.w) * r.h;
  }
  layer_.end_update();
  std::swap(previous_, current_);
  previous_origin_ = origin;
  previous_scale_ = scale;
}

void PanelCache::composite(const std::vector<PixelRect>& regions) {
  pieces_.clear();
  for (const PixelRect& c : covered_)
    for (const PixelRect& r : regions)
      if (const PixelRect piece = intersection(c, r); !empty(piece)) pieces_.push_back(piece);
  layer_.composite(pieces_);
}

void PanelCache::redraw(ImDrawData* data, const PixelRect& rect, int height) {
  // The rectangle in ImGui's coordinates (top-left origin); its edges are whole framebuffer pixels, so the
  // backend's scissor boxes (truncated to int) end exactly on them.
  const ImVec2 origin = data->DisplayPos, scale = data->FramebufferScale;
  const float top = static_cast<float>(height - rect.y - rect.h), bottom = static_cast<float>(height - rect.y);
  const ImVec4 limit(origin.x + static_cast<float>(rect.x) / scale.x, origin.y + top / scale.y,
                     origin.x + static_cast<float>(rect.x + rect.w) / scale.x, origin.y + bottom / scale.y);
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
