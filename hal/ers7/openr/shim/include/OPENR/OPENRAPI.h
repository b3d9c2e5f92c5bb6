// OPEN-R shim: the OPENR:: system calls the binding uses.
#ifndef AIBO_OPENR_SHIM_OPENRAPI_H
#define AIBO_OPENR_SHIM_OPENRAPI_H

#include <OPENR/ODataFormats.h>

namespace OPENR {

// Looks up a primitive (joint, sensor, camera) by its locator, e.g. "PRM:/r1/c1-Joint2:11".
OStatus OpenPrimitive(const char* locator, OPrimitiveID* id);
// A command vector for `num_commands` primitives in memory the effector can read.
OStatus NewCommandVectorData(std::size_t num_commands, MemoryRegionID* mem_id,
                             OCommandVectorData** vector);
OStatus SetMotorPower(OPower power);
OStatus EnableJointGain(OPrimitiveID id);
OStatus GetTime(SystemTime* time);

}  // namespace OPENR

#endif
