// FHDOF extraction speed on a 1920x1080 video, decode included.
//
//   fhdof_bench [--video V] [--frames N] [--codec mp4v|avc1|mjpg] [--quick]
//
// Makes a 1920x1080 test video from ../shared/data/video-samples/box.mp4
// (640x480, upscaled with INTER_LINEAR, written with cv::VideoWriter to a
// temporary file) unless --video is given, then prints for each setting:
//  * end-to-end wall-clock fps of ExtractFeatures (decode thread + feature
//    thread + flow worker), as the apps run it, and
//  * per-stage CPU and wall milliseconds a frame, measured sequentially:
//    decode, prepare (colour conversion + resizing), detection (+ histogram),
//    flow (+ magnitude + grid resampling), and the rate these CPU costs allow
//    on 2 cores (slowest thread, total work / 2). CPU time is reported because
//    the 2-core build machine is shared: wall times there vary several-fold.
// Settings: the paper-faithful one (Farnebäck at full resolution), the
// default, and a few alternatives. Not a test: figures depend on the machine
// and on what else runs on it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <thread>
#include <vector>

#include "artis/features/dense_flow.h"
#include "artis/features/extractor.h"
#include "artis/features/fhdof.h"
#include "artis/io/video_source.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double ProcessCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) +
         1e-6 * static_cast<double>(ts.tv_nsec);
}

// Accumulates wall and process CPU time of one stage.
struct Stage {
  double wall_ms = 0.0;
  double cpu_ms = 0.0;
  int count = 0;
  Clock::time_point t0;
  double c0 = 0.0;
  void Start() {
    t0 = Clock::now();
    c0 = ProcessCpuMs();
  }
  void Stop() {
    wall_ms +=
        std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    cpu_ms += ProcessCpuMs() - c0;
    ++count;
  }
  double WallMs() const { return count > 0 ? wall_ms / count : 0.0; }
  double CpuMs() const { return count > 0 ? cpu_ms / count : 0.0; }
};

std::string MakeVideo(const std::string& sample,
                      int frames,
                      const std::string& codec) {
  cv::VideoCapture in(sample);
  if (!in.isOpened()) {
    std::fprintf(stderr, "cannot open %s\n", sample.c_str());
    std::exit(1);
  }
  const bool mjpg = codec == "mjpg";
  const std::string path =
      (fs::temp_directory_path() /
       ("artis_fhdof_bench_1080p_" + codec + (mjpg ? ".avi" : ".mp4")))
          .string();
  const int fourcc = codec == "avc1"
                         ? cv::VideoWriter::fourcc('a', 'v', 'c', '1')
                     : mjpg ? cv::VideoWriter::fourcc('M', 'J', 'P', 'G')
                            : cv::VideoWriter::fourcc('m', 'p', '4', 'v');
  cv::VideoWriter out(path, cv::CAP_FFMPEG, fourcc, 30.0, cv::Size(1920, 1080));
  if (!out.isOpened()) {
    std::fprintf(
        stderr, "cannot write %s with codec %s\n", path.c_str(), codec.c_str());
    std::exit(1);
  }
  cv::Mat f, big;
  int n = 0;
  while (n < frames) {
    if (!in.read(f)) {  // loop the sample if it is shorter
      in.set(cv::CAP_PROP_POS_FRAMES, 0);
      if (!in.read(f)) break;
    }
    cv::resize(f, big, cv::Size(1920, 1080), 0, 0, cv::INTER_LINEAR);
    out.write(big);
    ++n;
  }
  return path;
}

struct Setting {
  std::string name;
  std::string json;  // overrides of the default FhdofOptions
};

void Run(const std::string& video, const Setting& s, int max_frames) {
  artis::features::ExtractorOptions options;
  artis::features::ApplyOptionsJson(s.json, &options);
  artis::io::VideoSourceOptions so;
  so.end_frame = max_frames;

  // End to end, pipelined (the way apps and Python run it).
  auto extractor = artis::features::FrameFeatureExtractor::Create(options);
  auto source = artis::io::VideoSource::Open(video, so);
  artis::Descriptors d;
  artis::features::ExtractTimings t;
  artis::features::ExtractFeatures(
      source.get(), extractor.get(), &d, {}, {}, &t);
  const double fps = t.frames / t.total_s;

  // Per stage, sequential on this thread: wall time and process CPU time
  // (all threads, so OpenCV's and FFmpeg's helpers count; CPU time is much
  // less sensitive than wall time to other jobs on the machine).
  const artis::features::FhdofOptions& fo = options.fhdof;
  artis::features::FhdofExtractor prep(fo);
  auto detector = artis::features::KeypointDetector::Create(fo.detector);
  artis::features::DenseFlow dense_flow(fo.flow);
  auto source2 = artis::io::VideoSource::Open(video, so);
  cv::Mat frame, magnitude;
  artis::features::FhdofPreparedFrame prepared;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat histogram;
  Stage decode, prepare, detect, flow;
  int n = 0;
  while (true) {
    decode.Start();
    const bool ok = source2->Read(&frame);
    decode.Stop();
    if (!ok) break;
    prepare.Start();
    prep.Prepare(frame, &prepared);
    prepare.Stop();
    detect.Start();
    detector->Detect(prepared.detection_gray, &keypoints);
    artis::features::ComputeFeatureHistogram(
        keypoints, prepared.detection_gray.size(), fo.histogram, &histogram);
    detect.Stop();
    if (n > 0) flow.Start();  // frame 0 has no flow
    dense_flow.PushPrepared(prepared.flow_gray,
                            prepared.input_width,
                            {fo.histogram.grid_cols, fo.histogram.grid_rows},
                            &magnitude);
    if (n > 0) flow.Stop();
    ++n;
  }
  // Threads: decode+prepare | detection | flow. On 2 cores the rate is
  // bounded by the slowest thread and by total CPU work / 2.
  const double a = decode.CpuMs() + prepare.CpuMs();
  const double work = a + detect.CpuMs() + flow.CpuMs();
  const double bound =
      std::min(1e3 / std::max({a, detect.CpuMs(), flow.CpuMs()}), 2e3 / work);
  std::printf(
      "%-32s %6.1f fps wall | CPU ms/frame: decode %5.1f prepare %4.1f detect "
      "%5.1f "
      "flow %7.1f | 2-core bound %5.1f fps | wall ms: %5.1f %4.1f %5.1f %7.1f "
      "(%d frames)\n",
      s.name.c_str(),
      fps,
      decode.CpuMs(),
      prepare.CpuMs(),
      detect.CpuMs(),
      flow.CpuMs(),
      bound,
      decode.WallMs(),
      prepare.WallMs(),
      detect.WallMs(),
      flow.WallMs(),
      t.frames);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string video;
  std::string codec = "mp4v";
  int frames = 90;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--video" && i + 1 < argc)
      video = argv[++i];
    else if (a == "--frames" && i + 1 < argc)
      frames = std::atoi(argv[++i]);
    else if (a == "--codec" && i + 1 < argc)
      codec = argv[++i];
    else if (a == "--quick")
      quick = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--video V] [--frames N] [--codec "
                   "mp4v|avc1|mjpg] [--quick]\n",
                   argv[0]);
      return 2;
    }
  }
  bool made = false;
  if (video.empty()) {
    const fs::path here = fs::path(ARTIS_SOURCE_DIR);
    const fs::path sample =
        here.parent_path() / "shared/data/video-samples/box.mp4";
    if (!fs::exists(sample)) {
      std::fprintf(
          stderr, "%s is absent: pass --video\n", sample.string().c_str());
      return 1;
    }
    video = MakeVideo(sample.string(), frames, codec);
    made = true;
  }
  std::printf(
      "FHDOF extraction, %s (%d frames max), %u hardware threads, OpenCV %s\n",
      video.c_str(),
      frames,
      std::max(1u, std::thread::hardware_concurrency()),
      CV_VERSION);
  std::vector<Setting> settings = {
      {"default", "{}"},
      {"paper: farneback full-res", R"({"flow_width": 0})"},
  };
  if (!quick) {
    settings.push_back({"farneback 480 wide", R"({"flow_width": 480})"});
    settings.push_back({"farneback 640 wide", R"({"flow_width": 640})"});
    settings.push_back(
        {"dis fast 640 wide", R"({"flow": "dis", "flow_width": 640})"});
    settings.push_back(
        {"dis ultrafast 960 wide",
         R"({"flow": "dis", "dis_preset": "ultrafast", "flow_width": 960})"});
    settings.push_back(
        {"default, grid area resize", R"({"grid_resize": "area"})"});
    settings.push_back(
        {"default, detection at 1920x1080",
         R"({"working_width": 1920, "working_height": 1080, "patch_size": 30})"});
  }
  for (const auto& s : settings) {
    // The paper setting is slow: a few frames are enough.
    const bool slow = s.json.find("\"flow_width\": 0") != std::string::npos;
    Run(video, s, slow ? std::min(frames, 12) : frames);
  }
  if (made) fs::remove(video);
  return 0;
}
