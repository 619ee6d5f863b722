// Fuzz target: the label CSV reader (io::ReadRunLabels) and the action-list
// reader (io::ReadActionList). Bad input must give IoError (or
// std::invalid_argument); anything else (another exception, a crash, a
// sanitizer report) is a bug. An accepted file must satisfy the documented
// invariants and survive a write/read round trip unchanged.
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "artis/io/labels.h"
#include "artis/util/check.h"
#include "fuzz_util.h"

namespace {

void Require(bool ok) {
  if (!ok) std::abort();
}

void CheckAccepted(const artis::io::RunLabels& labels,
                   const std::vector<std::string>& actions) {
  int prev_end = -1;
  for (const auto& s : labels.segments) {
    Require(s.start >= 0 && s.end >= s.start && s.start > prev_end);
    if (!actions.empty()) {
      Require(s.action_id >= 0 &&
              s.action_id < static_cast<int>(actions.size()) &&
              actions[s.action_id] == s.action);
    }
    prev_end = s.end;
  }
  // Per-frame expansion of small label sets (large ones are valid too, but
  // would only test memory).
  if (labels.EndFrame() <= 100000) {
    const auto frames = labels.FrameActions(labels.EndFrame());
    Require(static_cast<int>(frames.size()) == labels.EndFrame());
  }
  // Round trip through the writer.
  const std::string out = artis::fuzz::ScratchDir() + "/roundtrip.csv";
  artis::io::WriteRunLabels(out, labels);
  const auto back = artis::io::ReadRunLabels(out, actions);
  Require(back.segments.size() == labels.segments.size());
  for (size_t i = 0; i < back.segments.size(); ++i) {
    Require(back.segments[i].action == labels.segments[i].action);
    Require(back.segments[i].start == labels.segments[i].start);
    Require(back.segments[i].end == labels.segments[i].end);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = artis::fuzz::WriteInput("run.csv", data, size);
  static const std::vector<std::string> kActions = {"attach side panels",
                                                    "attach bottom panel",
                                                    "attach rear panel",
                                                    "use screwdriver"};
  for (const std::vector<std::string>* actions :
       {static_cast<const std::vector<std::string>*>(nullptr), &kActions}) {
    const std::vector<std::string> none;
    const auto& list = actions ? *actions : none;
    try {
      CheckAccepted(artis::io::ReadRunLabels(path, list), list);
    } catch (const artis::IoError&) {
    } catch (const std::invalid_argument&) {
    }
    try {
      artis::io::ReadRunLabels(path, list, /*num_frames=*/300);
    } catch (const artis::IoError&) {
    } catch (const std::invalid_argument&) {
    }
  }
  try {
    const auto actions = artis::io::ReadActionList(path);
    Require(!actions.empty());
  } catch (const artis::IoError&) {
  }
  return 0;
}
