// Deliberately bad firmware source: formats text with printf (stdio is not for the robot).
#include <cstdio>
void report(int v) { std::printf("%d\n", v); }
