// OPEN-R shim: the receiving end of a connection.
#ifndef AIBO_OPENR_SHIM_OOBSERVER_H
#define AIBO_OPENR_SHIM_OOBSERVER_H

#include <OPENR/ObjcommEvent.h>

class OObserver {
 public:
  constexpr OObserver() = default;
  OObserver(const OObserver&) = delete;
  OObserver& operator=(const OObserver&) = delete;

  // Tells the connected subjects this observer can take the next message.
  OStatus AssertReady();
  OStatus DeassertReady();

  int endpoint = -1;  // shim kernel bookkeeping
};

#endif
