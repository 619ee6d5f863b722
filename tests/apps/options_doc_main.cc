// Prints docs/OPTIONS.md: the table of every option of the matchers and the
// feature methods, generated from their Visit descriptions. Regenerate with
//   build/tests/apps/artis_options_doc > docs/OPTIONS.md
// (the test apps/options_doc_current fails when the file is not current).

#include <cstdio>
#include <string>

#include "artis/deep/cnn_features.h"
#include "artis/features/extractor.h"
#include "artis/features/fhdof.h"
#include "artis/features/motion_histograms.h"
#include "artis/features/seqslam_descriptor.h"
#include "artis/features/stacked_features.h"
#include "artis/hands/hand_crop_features.h"
#include "artis/hands/hand_motion_features.h"
#include "artis/hands/hand_pose_features.h"
#include "artis/hands/palm_decoding.h"
#include "artis/io/video_source.h"
#include "artis/matching/matcher.h"
#include "artis/online/online_recognizer.h"
#include "artis/pipeline/evaluate_options.h"
#include "artis/util/options_doc.h"

int main() {
  using artis::util::OptionsMarkdownTable;
  std::string s =
      "# Options\n\n"
      "Generated from the options structs' one description (`Visit`, "
      "include/artis/util/options_visit.h) by\n"
      "`build/tests/apps/artis_options_doc > docs/OPTIONS.md`; the test "
      "`apps/options_doc_current` fails when\n"
      "this file is not current. Every row is a flag of the apps "
      "(`artis_match`, `artis_eval`, `artis_features`,\n"
      "`artis_online`) and a key of their `--config` files (JSON or YAML, "
      "nested or dotted: `fhdof: {search: {ds: 12}}`\n"
      "or `fhdof.search.ds: 12`), and an attribute of the Python classes "
      "(`artis.MatcherOptions().fhdof.search.ds`,\n"
      "`artis.FhdofOptions().grid_cols`). `--print-config` prints the "
      "effective configuration of a run\n"
      "(JSON; `--print-config=yaml` as YAML), which `--config` reads back to "
      "reproduce it; the outputs record it with\n"
      "the version: the first line of a matches CSV (`# artis <version> "
      "config: {...}`), `artis_match --json` and\n"
      "`--matrix` (`config`, `artis_version`), a feature file (`options`, "
      "`artis_version`) and `artis_eval`'s\n"
      "`summary.json` (`config`: the `artis.EvaluateOptions` of the run; "
      "`command_config`: the run as `--config`\n"
      "reads it; `artis_version`).\n\n";
  s += "## Matchers (`artis.MatcherOptions`)\n\n";
  s += OptionsMarkdownTable<artis::matching::MatcherOptions>("");
  s += "\n## Feature method `fhdof` (`artis.FhdofOptions`; the keys of a "
       "feature file's `options`)\n\n";
  s += OptionsMarkdownTable<artis::features::FhdofOptions>("features.fhdof.");
  s += "\n## Feature method `hofmbh` (`artis.HofMbhOptions`)\n\n";
  s += OptionsMarkdownTable<artis::features::HofMbhOptions>("features.hofmbh.");
  s += "\n## Feature method `seqslam` (`artis.SeqslamDescriptorOptions`)\n\n";
  s += OptionsMarkdownTable<artis::features::SeqslamDescriptorOptions>(
      "features.seqslam.");
  s += "\n## Feature method `cnn` (`artis.CnnFeatureOptions`; over "
       "`--cnn-preset`)\n\n";
  s += OptionsMarkdownTable<artis::deep::CnnFeatureOptions>("features.cnn.");
  s += "\n## Feature method `hands` (`artis.HandFeatureOptions`)\n\n";
  s +=
      OptionsMarkdownTable<artis::hands::HandFeatureOptions>("features.hands.");
  s += "\n## Feature method `cnn_hands` (`artis.HandCropOptions`; keys of "
       "its `--feature-options` JSON or its stack block, no flags)\n\n";
  s += OptionsMarkdownTable<artis::hands::HandCropOptions>("", {}, false);
  s += "\n## Feature method `hofmbh_hands` (`artis.HandMotionOptions`; keys "
       "of its `--feature-options` JSON or its stack block, no flags)\n\n";
  s += OptionsMarkdownTable<artis::hands::HandMotionOptions>("", {}, false);
  s += "\n## Palm detector post-processing (`hands::SsdAnchorOptions`, "
       "`hands::PalmDecodingOptions`)\n\n"
       "MediaPipe's palm_detection_cpu.pbtxt values, fixed by the palm model: "
       "described here, not settable from\n"
       "the apps (the tracker's `min_detection_confidence` and "
       "`nms_threshold` set `min_score_thresh` and\n"
       "`min_suppression_threshold`).\n\n";
  s += OptionsMarkdownTable<artis::hands::SsdAnchorOptions>(
      "anchors.", {}, false);
  s += "\n";
  s += OptionsMarkdownTable<artis::hands::PalmDecodingOptions>(
      "decoding.", {}, false);
  s += "\n## Feature method `stack` (`--features.stack.*`; the blocks' "
       "options: their methods' rows)\n\n";
  s += OptionsMarkdownTable<artis::features::StackOptions>("features.stack.");
  s += "\n## Video source (`artis.VideoSourceOptions`; also `--start-frame`, "
       "`--end-frame`, `--stride`, `--allow-truncated`)\n\n";
  s += OptionsMarkdownTable<artis::io::VideoSourceOptions>("video.");
  s += "\n## Decode pipeline (`artis.PipelineOptions`; also `--threaded`, "
       "`--queue-size`)\n\n";
  s += OptionsMarkdownTable<artis::features::PipelineOptions>("pipeline.");
  s += "\n## Dataset evaluation (`artis_eval`; `artis.EvaluateOptions`; its "
       "`features`, `video`, `pipeline` and `matcher`: the rows above)\n\n"
       "Other names: `--out`/`-o`, `--cache`, `--methods`, `--pairs`, "
       "`--figures`, `--fixed-threshold`, `--area-mode`,\n"
       "`--frame-tolerance`, `--count-unmatchable-frames`, `--random-seeds`, "
       "`--high-confidence`; the dataset is the\n"
       "positional argument.\n\n";
  s += OptionsMarkdownTable<artis::pipeline::EvaluateOptions>(
      "eval.", {"dataset", "features.", "video.", "pipeline.", "matcher."});
  s += "\n## On-line recognizer (`artis_online`; "
       "`artis.OnlineRecognizerOptions`; its tracker: the `--track.*` "
       "rows above)\n\n";
  s += OptionsMarkdownTable<artis::online::OnlineRecognizerOptions>(
      "online.", {"method", "tracker."});
  std::fputs(s.c_str(), stdout);
  return 0;
}
