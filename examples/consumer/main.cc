// Reads a video through the installed ARTiS library and prints what it saw;
// with --tpdf also recognises it on-line against itself with TPDF (CNN frame
// features from the installed tree's default model).
#include <artis/deep/cnn_features.h>
#include <artis/io/labels.h>
#include <artis/io/video_source.h>
#include <artis/online/online_recognizer.h>
#include <artis/util/check.h>
#include <artis/util/version.h>

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3 || (argc == 3 && std::strcmp(argv[2], "--tpdf"))) {
    std::fprintf(stderr, "usage: artis_consumer VIDEO [--tpdf]\n");
    return 2;
  }
  try {
    auto source = artis::io::VideoSource::Open(argv[1]);
    cv::Mat frame;
    int frames = 0;
    while (source->Read(&frame)) ++frames;
    std::printf("artis %s: frames=%d size=%dx%d fps=%.2f\n",
                artis::Version(),
                frames,
                source->frame_size().width,
                source->frame_size().height,
                source->fps());
    if (argc == 3) {
      std::printf("model=%s\n", artis::deep::ResolveModelPath("").c_str());
      artis::io::RunLabels labels;
      labels.segments.push_back({"all", 0, frames - 1, -1});
      artis::online::OnlineRecognizerOptions o;
      o.method = artis::online::OnlineMethod::kTpdf;
      o.pooling.window = 8;
      auto recognizer = artis::online::OnlineRecognizer::FromReference(
          argv[1], labels, {}, o);
      auto again = artis::io::VideoSource::Open(argv[1]);
      int matched = 0;
      while (again->Read(&frame)) {
        matched += recognizer->Push(frame).ref_frame >= 0;
      }
      std::printf("tpdf: matched=%d of %d\n", matched, frames);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "artis_consumer: %s\n", e.what());
    return 1;
  }
}
