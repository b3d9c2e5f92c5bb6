// OPEN-R shim: the basic OPEN-R types, reproduced from the public description of the API (names
// and meanings as Sony's SDK documents them; definitions written for this project). Only what the
// ERS-7 binding uses. With a real SDK (OPENR_SDK_DIR) none of the shim is compiled.
#ifndef AIBO_OPENR_SHIM_OPENR_H
#define AIBO_OPENR_SHIM_OPENR_H

#include <cstddef>
#include <cstdint>

typedef std::uint8_t byte;
typedef std::uint16_t word;
typedef std::int16_t sword;
typedef std::uint32_t longword;
typedef std::int32_t slongword;

enum OStatus {
  oSUCCESS = 0,
  oFAIL = 1,
  oPARAMERROR = 2,
  oNOT_FOUND = 3,
  oNO_MEMORY = 4,
  oBUSY = 5,
};

typedef longword OPrimitiveID;
const OPrimitiveID oprimitiveID_UNDEF = 0xffffffffu;
typedef longword MemoryRegionID;
typedef longword OVRSyncKey;

typedef longword OPower;
const OPower opowerOFF = 0;
const OPower opowerON = 1;

struct SystemTime {
  longword seconds;
  longword useconds;
};

// Passed to DoInit/DoStart/DoStop/DoDestroy; the binding does not look inside.
class OSystemEvent {
 public:
  constexpr OSystemEvent() = default;
};

#endif
