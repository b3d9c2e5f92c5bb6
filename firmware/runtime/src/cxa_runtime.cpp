// The one C++ runtime hook firmware needs without exceptions and RTTI: the entry a vtable slot of
// a pure virtual function points to. Defining it here keeps libsupc++ (and its heap and
// exception machinery) out of the robot build.
#include "firmware/runtime/fatal.h"

extern "C" void __cxa_pure_virtual() {  // NOLINT(bugprone-reserved-identifier)
  aibo::fatal(aibo::FatalCode::kPureVirtualCall, "__cxa_pure_virtual");
}
