#include "ui/drift_panel.h"

#include <imgui.h>

#include "ui/message_line.h"
#include "ui/number_format.h"
#include "ui/plot.h"
#include "ui/value_slider.h"

namespace qv {

void draw_drift_panel(DriftPanelState& s) {
  ImGui::PushTextWrapPos(0.0f);  // wraps at the panel's edge at any width or content scale
  ImGui::TextDisabled("the same small rotations, accumulated in float");
  ImGui::PopTextWrapPos();
  DriftSettings edit = s.settings;
  ImGui::InputInt("steps", &edit.steps, 1000, 100000);
  value_slider("max step", &edit.max_step_deg, 0.01f, 10.0f, NumberKind::fraction, "deg", nullptr,
               ImGuiSliderFlags_Logarithmic);
  ImGui::InputInt("correct every", &edit.correct_every);
  int seed = static_cast<int>(edit.seed);
  ImGui::InputInt("seed", &seed);
  edit.seed = static_cast<unsigned>(seed);
  if (Expected<void> usable = validate(edit)) {
    s.settings = edit;
    s.error.clear();
  } else {
    s.error = usable.error().message;  // the run keeps its last usable settings
  }
  if (ImGui::Button("Run") || !s.ran) {
    // s.settings passed validate(), so the run cannot be refused.
    s.series = run_drift(s.settings).value_or(DriftSeries{});
    s.ran = true;
  }
  ImGui::SameLine();
  ImGui::TextDisabled("%d steps", s.settings.steps);
  refusal_line(s.error);
  if (s.series.step.empty()) return;

  std::vector<PlotSeries> series = {
      {"R", s.series.matrix_error, IM_COL32(240, 120, 80, 255)},
      {"q", s.series.quat_error, IM_COL32(90, 170, 255, 255)},
      {"R fixed", s.series.matrix_error_corrected, IM_COL32(240, 200, 120, 255)},
      {"q fixed", s.series.quat_error_corrected, IM_COL32(150, 220, 255, 255)},
  };
  PlotOptions options;
  options.log_y = true;
  options.size = ImVec2(0.0f, 120.0f);
  options.x_label = "step";
  options.y_label = "||R R^T - I|| (R) and ||q| - 1| (q), log scale";
  draw_plot("drift", series, options);
  if (ImGui::BeginTable("final", 3, ImGuiTableFlags_Borders)) {
    ImGui::TableSetupColumn("at the end");
    ImGui::TableSetupColumn("raw");
    ImGui::TableSetupColumn("corrected");
    ImGui::TableHeadersRow();
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted("||R R^T - I||");
    ImGui::TableSetColumnIndex(1);
    ImGui::TextUnformatted(format_number(s.series.matrix_error.back(), NumberKind::ratio).c_str());
    ImGui::TableSetColumnIndex(2);
    ImGui::TextUnformatted(format_number(s.series.matrix_error_corrected.back(), NumberKind::ratio).c_str());
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted("||q| - 1|");
    ImGui::TableSetColumnIndex(1);
    ImGui::TextUnformatted(format_number(s.series.quat_error.back(), NumberKind::ratio).c_str());
    ImGui::TableSetColumnIndex(2);
    ImGui::TextUnformatted(format_number(s.series.quat_error_corrected.back(), NumberKind::ratio).c_str());
    ImGui::EndTable();
  }
}

}  // namespace qv
