// Reads a video through the installed ARTiS library and prints what it saw.
#include <artis/io/video_source.h>
#include <artis/util/check.h>
#include <artis/util/version.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: artis_consumer VIDEO\n");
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
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "artis_consumer: %s\n", e.what());
    return 1;
  }
}
