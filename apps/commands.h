#pragma once

namespace artis::apps {

// One function per command; each returns the process exit code.
int RunSynth(int argc, char** argv);
int RunFeatures(int argc, char** argv);
int RunMatch(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunOnline(int argc, char** argv);
int RunHands(int argc, char** argv);

}  // namespace artis::apps
