#include "artis/features/extractor.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "artis/features/hofmbh_features.h"
#include "artis/features/seqslam_descriptor.h"
#include "artis/features/stacked_features.h"
#include "artis/util/check.h"
#include "artis/util/options_json.h"

namespace artis::features {
namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

Json ParseObject(const std::string& text, const char* what) {
  Json j;
  try {
    j = Json::parse(text.empty() ? std::string("{}") : text);
  } catch (const Json::parse_error& e) {
    throw std::invalid_argument(std::string(what) +
                                " is not valid JSON: " + e.what());
  }
  ARTIS_THROW_CHECK(j.is_object(),
                    what << " must be a JSON object, got " << j.dump());
  return j;
}

Json FhdofToJson(const FhdofOptions& o) { return util::OptionsToJson(o); }

void ApplyFhdofJson(const Json& j, FhdofOptions* o) {
  util::ApplyOptionsJson(j, o, "fhdof options");
}

// The FHDOF method.

class FhdofFrameExtractor : public FrameFeatureExtractor {
 public:
  explicit FhdofFrameExtractor(const FhdofOptions& options) : impl_(options) {}

  int dim() const override { return impl_.dim(); }
  std::string method() const override { return "fhdof"; }
  std::string OptionsJson() const override {
    return FhdofOptionsToJson(impl_.options());
  }
  cv::Size grid() const override {
    return {impl_.options().histogram.grid_cols,
            impl_.options().histogram.grid_rows};
  }

  void Prepare(const cv::Mat& frame, PreparedFrame* prepared) const override {
    prepared->images.resize(2);
    FhdofPreparedFrame p;
    p.detection_gray =
        prepared->images[0];  // shares the buffers: no reallocation
    p.flow_gray = prepared->images[1];
    impl_.Prepare(frame, &p);
    prepared->images[0] = p.detection_gray;
    prepared->images[1] = p.flow_gray;
    prepared->input_size = frame.size();
  }

  void PushPrepared(const PreparedFrame& prepared, float* out) override {
    ARTIS_THROW_CHECK(prepared.images.size() == 2,
                      "fhdof: prepared frame must hold 2 images, got "
                          << prepared.images.size());
    pushed_.detection_gray = prepared.images[0];
    pushed_.flow_gray = prepared.images[1];
    pushed_.input_width = prepared.input_size.width;
    impl_.PushPrepared(pushed_, out);
  }

  void Reset() override { impl_.Reset(); }

  int FinalizeRows() const override {
    return impl_.options().first_frame == FirstFrameRule::kCopySecond ? 2 : 0;
  }

  void Finalize(Descriptors* d) const override {
    if (impl_.options().first_frame == FirstFrameRule::kCopySecond &&
        d->rows() >= 2) {
      d->row(0) = d->row(1);
    }
  }

 private:
  FhdofExtractor impl_;
  FhdofPreparedFrame pushed_;
};

// The SeqSLAM baseline ("seqslam").

Json SeqslamToJson(const SeqslamDescriptorOptions& o) {
  return util::OptionsToJson(o);
}

SeqslamDescriptorOptions SeqslamFromJson(const std::string& text) {
  SeqslamDescriptorOptions o;
  util::ApplyOptionsJsonText(text, &o, "seqslam options");
  ThrowIfInvalid(o, "SeqslamDescriptorOptions");
  return o;
}

class SeqslamFrameExtractor : public FrameFeatureExtractor {
 public:
  explicit SeqslamFrameExtractor(const SeqslamDescriptorOptions& options)
      : options_(options) {}
  int dim() const override { return SeqslamDescriptorDimension(options_); }
  std::string method() const override { return "seqslam"; }
  std::string OptionsJson() const override {
    return SeqslamToJson(options_).dump();
  }
  cv::Size grid() const override { return {options_.width, options_.height}; }
  void PushPrepared(const PreparedFrame& prepared, float* out) override {
    ARTIS_THROW_CHECK(!prepared.images.empty(),
                      "seqslam: empty prepared frame");
    ComputeSeqslamDescriptor(prepared.images[0], options_, out);
  }
  void Reset() override {}

 private:
  SeqslamDescriptorOptions options_;
};

// Registry.

struct Registry {
  std::mutex mutex;
  std::map<std::string, ExtractorFactory> factories;
  std::set<std::string> missing_blocks;  // RegisterMissingBlocks()
};

Registry& GetRegistry() {
  static Registry* registry = [] {
    auto* r = new Registry();
    r->factories["fhdof"] = [](const ExtractorOptions& o)
        -> std::unique_ptr<FrameFeatureExtractor> {
      return std::make_unique<FhdofFrameExtractor>(o.fhdof);
    };
    r->factories["seqslam"] = [](const ExtractorOptions& o)
        -> std::unique_ptr<FrameFeatureExtractor> {
      return std::make_unique<SeqslamFrameExtractor>(
          SeqslamFromJson(o.method_options_json));
    };
    // Local motion descriptors (hofmbh_features.h) and the combination of
    // methods (stacked_features.h).
    r->factories["hofmbh"] = CreateHofMbhFrameExtractor;
    r->factories["stack"] = CreateStackFrameExtractor;
    return r;
  }();
  return *registry;
}

}  // namespace

bool ExtractorOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION(!method.empty(), method, "must name a registered method");
  if (method == "fhdof" && !fhdof.Check(why)) return false;
  return true;
}

std::string SeqslamOptionsToJson(const SeqslamDescriptorOptions& options) {
  return SeqslamToJson(options).dump();
}

std::string FhdofOptionsToJson(const FhdofOptions& options) {
  return FhdofToJson(options).dump();
}

void ApplyOptionsJson(const std::string& json, ExtractorOptions* options) {
  ARTIS_THROW_CHECK(options != nullptr, "ApplyOptionsJson: options is null");
  const Json j = ParseObject(json, "options");
  if (options->method == "fhdof") {
    ApplyFhdofJson(j, &options->fhdof);
    return;
  }
  Json merged =
      ParseObject(options->method_options_json, "method_options_json");
  merged.update(j);
  options->method_options_json = merged.dump();
}

void FrameFeatureExtractor::Prepare(const cv::Mat& frame,
                                    PreparedFrame* prepared) const {
  prepared->images.resize(1);
  frame.copyTo(prepared->images[0]);
  prepared->input_size = frame.size();
}

void FrameFeatureExtractor::Push(const cv::Mat& frame, float* out) {
  Prepare(frame, &push_prepared_);
  PushPrepared(push_prepared_, out);
}

Eigen::RowVectorXf FrameFeatureExtractor::Push(const cv::Mat& frame) {
  Eigen::RowVectorXf row(dim());
  Push(frame, row.data());
  return row;
}

std::unique_ptr<FrameFeatureExtractor> FrameFeatureExtractor::Create(
    const ExtractorOptions& options) {
  ThrowIfInvalid(options, "ExtractorOptions");
  ExtractorFactory factory;
  {
    Registry& r = GetRegistry();
    std::lock_guard<std::mutex> lock(r.mutex);
    auto it = r.factories.find(options.method);
    if (it == r.factories.end()) {
      std::string names;
      for (const auto& [name, f] : r.factories)
        names += (names.empty() ? "" : ", ") + name;
      throw std::invalid_argument("Unknown feature method \"" + options.method +
                                  "\"; registered: " + names);
    }
    factory = it->second;
  }
  auto extractor = factory(options);
  ARTIS_THROW_CHECK(extractor != nullptr,
                    "factory of \"" << options.method << "\" returned null");
  return extractor;
}

void RegisterExtractor(const std::string& method, ExtractorFactory factory) {
  ARTIS_THROW_CHECK(!method.empty(), "RegisterExtractor: empty method name");
  ARTIS_THROW_CHECK(factory != nullptr,
                    "RegisterExtractor: null factory for " << method);
  Registry& r = GetRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.factories[method] = std::move(factory);
}

void RegisterMissingBlocks(const std::string& method) {
  Registry& r = GetRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.missing_blocks.insert(method);
}

std::vector<int> MissingBlocksOf(const ExtractorOptions& options) {
  std::vector<std::string> methods = {options.method};
  if (options.method == "stack")
    methods =
        StackOptionsFromJson(options.method_options_json, options).methods;
  bool marked = false;
  {
    Registry& r = GetRegistry();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const std::string& m : methods)
      marked |= r.missing_blocks.count(m) > 0;
  }
  if (!marked) return {};
  return FrameFeatureExtractor::Create(options)->MissingBlocks();
}

std::vector<std::string> RegisteredExtractors() {
  Registry& r = GetRegistry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& [name, f] : r.factories) names.push_back(name);
  return names;
}

bool PipelineOptions::Check(std::string* why) const {
  ARTIS_CHECK_OPTION_GE(queue_size, 1);
  return true;
}

// Streaming extraction

namespace {

struct Slot {
  cv::Mat frame;
  PreparedFrame prepared;
};

// Bounded queue of frame slots between the decode thread and the caller:
// `free` slots go to the decoder, `full` ones to the feature computation.
class SlotQueue {
 public:
  explicit SlotQueue(int size) : slots_(static_cast<size_t>(size)) {
    for (int i = 0; i < size; ++i) free_.push_back(i);
  }
  Slot& slot(int i) { return slots_[static_cast<size_t>(i)]; }

  // Decoder side. Returns -1 when cancelled.
  int AcquireFree() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !free_.empty() || cancelled_; });
    if (cancelled_) return -1;
    const int i = free_.front();
    free_.pop_front();
    return i;
  }
  void PushFull(int i) {
    std::lock_guard<std::mutex> lock(mutex_);
    full_.push_back(i);
    cv_.notify_all();
  }
  void FinishProducer(std::exception_ptr error) {
    std::lock_guard<std::mutex> lock(mutex_);
    finished_ = true;
    error_ = error;
    cv_.notify_all();
  }

  // Consumer side. Returns -1 at the end of the stream (rethrows decode
  // errors).
  int AcquireFull() {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !full_.empty() || finished_; });
    if (full_.empty()) {
      if (error_) std::rethrow_exception(error_);
      return -1;
    }
    const int i = full_.front();
    full_.pop_front();
    return i;
  }
  void Release(int i) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(i);
    cv_.notify_all();
  }
  void Cancel() {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
    cv_.notify_all();
  }

 private:
  std::vector<Slot> slots_;
  std::deque<int> free_;
  std::deque<int> full_;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool finished_ = false;
  bool cancelled_ = false;
  std::exception_ptr error_;
};

}  // namespace

namespace {

// The decode/feature loop of both ExtractFeatures forms: every row goes to
// `emit` as soon as it is computed; Finalize() is the caller's.
int ExtractRows(io::VideoSource* source,
                FrameFeatureExtractor* extractor,
                const std::function<void(const float* row)>& emit,
                const ExtractProgress& progress,
                const PipelineOptions& pipeline,
                ExtractTimings* timings) {
  ARTIS_THROW_CHECK(source != nullptr, "ExtractFeatures: source is null");
  ARTIS_THROW_CHECK(extractor != nullptr, "ExtractFeatures: extractor is null");
  ThrowIfInvalid(pipeline, "PipelineOptions");
  const auto t_start = Clock::now();
  ExtractTimings t;
  const int dim = extractor->dim();
  const int total = source->frame_count();
  std::vector<float> row(static_cast<size_t>(std::max(dim, 1)));
  extractor->Reset();
  int done = 0;
  auto append_row = [&](const PreparedFrame& prepared) {
    const auto t0 = Clock::now();
    extractor->PushPrepared(prepared, row.data());
    t.features_s += SecondsSince(t0);
    emit(row.data());
    ++done;
    if (progress) progress(done, total);
  };

  if (!pipeline.threaded) {
    Slot slot;
    while (true) {
      auto t0 = Clock::now();
      if (!source->Read(&slot.frame)) break;
      t.decode_s += SecondsSince(t0);
      t0 = Clock::now();
      extractor->Prepare(slot.frame, &slot.prepared);
      t.prepare_s += SecondsSince(t0);
      append_row(slot.prepared);
    }
  } else {
    SlotQueue queue(pipeline.queue_size);
    double decode_s = 0.0;
    double prepare_s = 0.0;
    std::thread decoder([&] {
      std::exception_ptr error;
      try {
        while (true) {
          const int i = queue.AcquireFree();
          if (i < 0) break;  // cancelled
          Slot& slot = queue.slot(i);
          auto t0 = Clock::now();
          const bool ok = source->Read(&slot.frame);
          decode_s += SecondsSince(t0);
          if (!ok) {
            queue.Release(i);
            break;
          }
          t0 = Clock::now();
          extractor->Prepare(slot.frame, &slot.prepared);
          prepare_s += SecondsSince(t0);
          queue.PushFull(i);
        }
      } catch (...) {
        error = std::current_exception();
      }
      queue.FinishProducer(error);
    });
    try {
      while (true) {
        const auto t0 = Clock::now();
        const int i = queue.AcquireFull();
        t.wait_s += SecondsSince(t0);
        if (i < 0) break;
        append_row(queue.slot(i).prepared);
        queue.Release(i);
      }
    } catch (...) {
      queue.Cancel();
      decoder.join();
      throw;
    }
    decoder.join();
    t.decode_s = decode_s;
    t.prepare_s = prepare_s;
  }

  t.frames = done;
  t.total_s = SecondsSince(t_start);
  if (timings != nullptr) *timings = t;
  return done;
}

}  // namespace

void ExtractFeatures(io::VideoSource* source,
                     FrameFeatureExtractor* extractor,
                     Descriptors* out,
                     const ExtractProgress& progress,
                     const PipelineOptions& pipeline,
                     ExtractTimings* timings) {
  ARTIS_THROW_CHECK(out != nullptr, "ExtractFeatures: out is null");
  ARTIS_THROW_CHECK(extractor != nullptr, "ExtractFeatures: extractor is null");
  ARTIS_THROW_CHECK(source != nullptr, "ExtractFeatures: source is null");
  const int dim = extractor->dim();
  const int total = source->frame_count();
  std::vector<float> rows;
  if (total > 0)
    rows.reserve(static_cast<size_t>(total) * static_cast<size_t>(dim));
  const int done = ExtractRows(
      source,
      extractor,
      [&](const float* row) { rows.insert(rows.end(), row, row + dim); },
      progress,
      pipeline,
      timings);
  out->resize(done, dim);
  if (!rows.empty())
    std::memcpy(out->data(), rows.data(), rows.size() * sizeof(float));
  extractor->Finalize(out);
}

int ExtractFeatures(io::VideoSource* source,
                    FrameFeatureExtractor* extractor,
                    const RowSink& sink,
                    const ExtractProgress& progress,
                    const PipelineOptions& pipeline,
                    ExtractTimings* timings) {
  ARTIS_THROW_CHECK(extractor != nullptr, "ExtractFeatures: extractor is null");
  ARTIS_THROW_CHECK(sink != nullptr, "ExtractFeatures: sink is empty");
  const int dim = extractor->dim();
  // The leading rows Finalize() may change are held back until they are all
  // there (or the source ends), finalized, then passed on.
  const int head_rows = extractor->FinalizeRows();
  Descriptors head(0, dim);
  std::vector<float> held;
  bool head_done = head_rows == 0;
  auto release_head = [&] {
    const Eigen::Index n =
        static_cast<Eigen::Index>(held.size() / std::max<size_t>(dim, 1));
    head.resize(n, dim);
    if (!held.empty())
      std::memcpy(head.data(), held.data(), held.size() * sizeof(float));
    extractor->Finalize(&head);
    for (Eigen::Index r = 0; r < head.rows(); ++r) sink(head.row(r).data());
    held.clear();
    head_done = true;
  };
  int held_count = 0;
  const int done = ExtractRows(
      source,
      extractor,
      [&](const float* row) {
        if (head_done) {
          sink(row);
          return;
        }
        held.insert(held.end(), row, row + dim);
        ++held_count;
        if (head_rows > 0 && held_count >= head_rows) release_head();
      },
      progress,
      pipeline,
      timings);
  if (!head_done) release_head();
  return done;
}

io::FeatureFileMeta MakeFeatureFileMeta(const io::VideoSource& source,
                                        const FrameFeatureExtractor& extractor,
                                        int frames) {
  io::FeatureFileMeta meta;
  meta.method = extractor.method();
  meta.options_json = extractor.OptionsJson();
  meta.source = source.description();
  meta.frame_count = frames;
  meta.fps = source.fps();
  meta.frame_width = source.frame_size().width;
  meta.frame_height = source.frame_size().height;
  meta.grid_cols = extractor.grid().width;
  meta.grid_rows = extractor.grid().height;
  Json extra;
  extra["native_width"] = source.native_size().width;
  extra["native_height"] = source.native_size().height;
  extra["source_options"] = {{"width", source.options().width},
                             {"height", source.options().height},
                             {"start_frame", source.options().start_frame},
                             {"end_frame", source.options().end_frame},
                             {"stride", source.options().stride},
                             {"grayscale", source.options().grayscale}};
  meta.extra_json = extra.dump();
  return meta;
}

}  // namespace artis::features
