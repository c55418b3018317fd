// trajectory_trace.h: the trackball's trajectory through an event script, one JSON object per line
// (`quatview render --script S.jsonl --trace TRACE.jsonl`), and its comparison with a stored one
// (`--reference-trace`). A sample is taken after each script line has been handled by the replay
// (scripts/script_replay.h: the window's Viewer::handle), so a drift in a spin, a jump after a release or a
// changed default shows up at the first line it touches, even when the last picture still matches.
// A line: {"line":3,"t":0.016,"event":"move","orientation":[w,x,y,z],"mode":"incremental","spinning":false}
// — the script's line number, its time in seconds, its event name, the unit orientation quaternion in
// (w, x, y, z) order, the drag mode (absolute, incremental) and whether the model spins by itself.
// Orientations are compared as rotations: angle_between, so q and -q are the same (math/quaternion.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "error/error.h"
#include "scripts/event_script.h"
#include "trackball/trackball.h"

namespace qv {

struct TraceSample {
  int line = 0;  // the script's line (1-based)
  double t_s = 0.0;
  std::string event;  // event_name() of the line
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
  DragMode mode = DragMode::absolute;
  bool spinning = false;
};

// The sample of the trackball after `event` was handled.
TraceSample trace_sample(const ScriptEvent& event, const Trackball& trackball);

// One line without the newline; numbers in the shortest form that parses back exactly.
std::string format_trace_sample(const TraceSample& sample);
// Every sample, one line each ending in '\n'.
std::string format_trace(const std::vector<TraceSample>& samples);

// A stored trace is at most this many lines (an event script's own limit, event_script.h).
constexpr std::size_t kMaxTraceSamples = kMaxScriptEvents;

// Parses a trace file (blank lines allowed). A bad_input error starting with the path names the first
// malformed line: not JSON, a missing or unknown key, a wrong type, a quaternion that is not unit length
// (within 1e-3), an unknown mode. Only a regular file is read (a FIFO or a device is refused at once).
Expected<std::vector<TraceSample>> read_trace_file(const std::string& path);

// Within this angle two orientations are the same. The replay is deterministic on one machine (every
// sample repeats exactly); a float quaternion resolves about 2^-24 rad = 3.4e-6°, so 0.01° leaves room for
// rounding that differs between CPUs and math libraries, while a changed half-life, a jump or a different
// default moves the orientation by degrees.
constexpr double kDefaultTraceToleranceDeg = 0.01;

struct TraceComparison {
  bool pass = false;
  std::size_t compared = 0;    // samples present in both
  double max_angle_deg = 0.0;  // the largest orientation difference among them
  int first_difference = -1;   // index (0-based) of the first sample that differs, -1 when they all match
  std::string summary;         // one line: PASS/FAIL, the first difference and by how much, the largest angle
};

// Sample by sample: the same line, t and event (else the traces are of different scripts), then the same
// mode and spinning flag, then orientations within tolerance_deg; a trace shorter or longer than the
// reference differs at the first sample one of them lacks.
TraceComparison compare_traces(const std::vector<TraceSample>& actual, const std::vector<TraceSample>& reference,
                               double tolerance_deg);

}  // namespace qv
