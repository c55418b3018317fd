#include "viewer/typing_filter.h"

#include <utility>

namespace qv {

bool is_text_key(const InputEvent& key) {
  if (key.mods.ctrl || key.mods.alt) return false;
  const std::string& k = key.key;
  if (k.size() == 1) return (k[0] >= 'a' && k[0] <= 'z') || (k[0] >= '0' && k[0] <= '9');
  if (k.size() == 3 && k.compare(0, 2, "kp") == 0) return true;
  return k == "space" || k == "minus" || k == "equal" || k == "period" || k == "slash";
}

bool panels_keep_key(const InputEvent& key, bool pointer_over_panel, bool text_field_active) {
  return text_field_active || (pointer_over_panel && is_text_key(key));
}

TypingFilter::Outcome TypingFilter::add(const InputEvent& key) {
  const double t = key.time_s;
  const bool follows = t - last_s_ < kMaxGapS;
  const bool repeat = follows && key.key == last_key_;
  last_s_ = t;
  last_key_ = key.key;
  if (!follows) in_burst_ = false;
  if (in_burst_) {
    ++dropped_;
    return Outcome::dropped;
  }
  if (repeat && passing_) return Outcome::now;
  passing_ = false;
  held_.push_back(key);
  if (!repeat || held_.size() == 1) {
    ++counted_;
    due_s_ = t + kMaxGapS;
  }
  if (counted_ < kBurstKeys) return Outcome::held;
  in_burst_ = true;
  dropped_ = static_cast<int>(held_.size());
  held_.clear();
  counted_ = 0;
  return Outcome::dropped;
}

std::vector<InputEvent> TypingFilter::take_due(double t_s, double& due_s) {
  if (held_.empty() || t_s < due_s_) return {};
  due_s = due_s_;
  return take_held();
}

std::vector<InputEvent> TypingFilter::take_held() {
  counted_ = 0;
  passing_ = !held_.empty();
  return std::exchange(held_, {});
}

}  // namespace qv
