#include "artis/features/fhdof.h"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "artis/util/check.h"

namespace artis::features {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now() - t0)
      .count();
}

}  // namespace

bool FhdofOptions::Check(std::string* why) const {
  if (!detector.Check(why)) return false;
  if (!histogram.Check(why)) return false;
  if (!flow.Check(why)) return false;
  return true;
}

// A persistent thread that runs one job at a time for PushPrepared().
struct FhdofExtractor::Worker {
  std::thread thread;
  std::mutex mutex;
  std::condition_variable cv;
  std::function<void()> job;
  bool has_job = false;
  bool done = false;
  bool stop = false;
  std::exception_ptr error;

  Worker() {
    thread = std::thread([this] {
      std::unique_lock<std::mutex> lock(mutex);
      while (true) {
        cv.wait(lock, [this] { return has_job || stop; });
        if (stop) return;
        lock.unlock();
        std::exception_ptr e;
        try {
          job();
        } catch (...) {
          e = std::current_exception();
        }
        lock.lock();
        error = e;
        has_job = false;
        done = true;
        cv.notify_all();
      }
    });
  }
  ~Worker() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    cv.notify_all();
    thread.join();
  }
  void Start(std::function<void()> f) {
    std::lock_guard<std::mutex> lock(mutex);
    job = std::move(f);
    has_job = true;
    done = false;
    cv.notify_all();
  }
  void Wait() {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait(lock, [this] { return done; });
    if (error) {
      std::exception_ptr e = error;
      error = nullptr;
      std::rethrow_exception(e);
    }
  }
};

FhdofExtractor::FhdofExtractor(const FhdofOptions& options)
    : options_(options),
      flow_((ThrowIfInvalid(options, "FhdofOptions"), options.flow)) {
  detector_ = KeypointDetector::Create(options_.detector);
  if (options_.parallel_stages) worker_ = std::make_unique<Worker>();
}

FhdofExtractor::~FhdofExtractor() = default;

void FhdofExtractor::Prepare(const cv::Mat& frame,
                             FhdofPreparedFrame* prepared) const {
  ARTIS_THROW_CHECK(prepared != nullptr, "FHDOF: prepared is null");
  ARTIS_THROW_CHECK(!frame.empty(), "FHDOF: empty frame");
  ARTIS_THROW_CHECK(frame.depth() == CV_8U,
                    "FHDOF: frame must be 8-bit, got depth " << frame.depth());
  ARTIS_THROW_CHECK(
      frame.channels() == 1 || frame.channels() == 3 || frame.channels() == 4,
      "FHDOF: frame must have 1, 3 or 4 channels, got " << frame.channels());
  const cv::Size det_size(options_.histogram.working_width,
                          options_.histogram.working_height);
  const cv::Size flow_size = flow_.WorkingSize(frame.size());
  prepared->input_width = frame.cols;
  // Detection image: downscale (area averaging) first, then convert to gray
  // (fewer pixels to convert).
  thread_local cv::Mat small;
  const int code =
      frame.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY;
  if (det_size == frame.size()) {
    if (frame.channels() == 1) {
      frame.copyTo(prepared->detection_gray);
    } else {
      cv::cvtColor(frame, prepared->detection_gray, code);
    }
  } else if (frame.channels() == 1) {
    cv::resize(frame, prepared->detection_gray, det_size, 0, 0, cv::INTER_AREA);
  } else {
    cv::resize(frame, small, det_size, 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, prepared->detection_gray, code);
  }
  // Flow image: from the detection image when it is at least as large,
  // otherwise from the frame.
  if (flow_size == det_size) {
    prepared->detection_gray.copyTo(prepared->flow_gray);
  } else if (flow_size.width <= det_size.width &&
             flow_size.height <= det_size.height) {
    cv::resize(prepared->detection_gray,
               prepared->flow_gray,
               flow_size,
               0,
               0,
               cv::INTER_AREA);
  } else {
    flow_.Prepare(frame, &prepared->flow_gray);
  }
}

bool FhdofExtractor::PushPrepared(const FhdofPreparedFrame& prepared,
                                  float* out) {
  ARTIS_THROW_CHECK(out != nullptr, "FHDOF: out is null");
  ARTIS_THROW_CHECK(
      !prepared.detection_gray.empty() && !prepared.flow_gray.empty(),
      "FHDOF: prepared frame is empty (use Prepare())");
  const int cols = options_.histogram.grid_cols;
  const int rows = options_.histogram.grid_rows;
  const cv::Size grid(cols, rows);
  bool has_flow = false;
  auto run_flow = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    has_flow = flow_.PushPrepared(
        prepared.flow_gray, prepared.input_width, grid, &magnitude_);
    last_flow_ms_ = MsSince(t0);
  };
  auto run_detection = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    detector_->Detect(prepared.detection_gray, &keypoints_);
    ComputeFeatureHistogram(keypoints_,
                            prepared.detection_gray.size(),
                            options_.histogram,
                            &histogram_);
    last_detection_ms_ = MsSince(t0);
  };
  if (worker_) {
    worker_->Start(run_flow);
    std::exception_ptr detection_error;
    try {
      run_detection();
    } catch (...) {
      detection_error = std::current_exception();
    }
    worker_->Wait();  // always wait, so the job's references stay valid
    if (detection_error) std::rethrow_exception(detection_error);
  } else {
    run_flow();
    run_detection();
  }
  if (!has_flow) {
    // First frame: no predecessor, so no flow and an all-zero descriptor.
    std::fill(out, out + dim(), 0.0f);
    return false;
  }
  for (int r = 0; r < rows; ++r) {
    const float* m = magnitude_.ptr<float>(r);
    const float* h = histogram_.ptr<float>(r);
    float* o = out + static_cast<size_t>(r) * cols;
    for (int c = 0; c < cols; ++c) o[c] = h[c] * m[c];
  }
  return true;
}

bool FhdofExtractor::Push(const cv::Mat& frame, float* out) {
  Prepare(frame, &push_prepared_);
  return PushPrepared(push_prepared_, out);
}

void FhdofExtractor::Reset() { flow_.Reset(); }

}  // namespace artis::features
