#include "artis/online/causal_matcher.h"

#include "artis/util/check.h"
#include "difference_matcher.h"
#include "tpdf_matcher.h"
#include "track_matcher.h"

namespace artis::online {

std::unique_ptr<CausalMatcher> CreateCausalMatcher(
    const Descriptors& reference,
    const io::RunLabels& labels,
    const std::vector<std::string>& actions,
    const OnlineRecognizerOptions& options) {
  ThrowIfInvalid(options, "OnlineRecognizerOptions");
  switch (options.method) {
    case OnlineMethod::kFhdof:
      return std::make_unique<internal::FhdofMatcher>(reference, options);
    case OnlineMethod::kSeqslam:
      return std::make_unique<internal::SeqslamMatcher>(reference, options);
    case OnlineMethod::kTpdf:
      return std::make_unique<internal::TpdfMatcher>(reference, options);
    case OnlineMethod::kTrack:
      return std::make_unique<internal::TrackMatcher>(
          reference, labels, actions, options);
  }
  throw std::invalid_argument("CreateCausalMatcher: unknown method");
}

}  // namespace artis::online
