// aibo-sim: the host simulator's command line. Until the simulator and the vision pipeline land,
// it states what the firmware build contains and exits.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--help") != 0) {
    std::fprintf(stderr, "aibo-sim: unknown command '%s' (try --help)\n", argv[1]);
    return 2;
  }
  std::printf(
      "aibo-sim: host simulator for the Sony ERS-7 vision firmware\n"
      "firmware libraries built: runtime (fatal-error seam, C++ runtime hook), HAL (OPEN-R and\n"
      "simulator backends), fixed_point\n"
      "the simulated world, the camera model and the vision pipeline are not built yet\n");
  return 0;
}
