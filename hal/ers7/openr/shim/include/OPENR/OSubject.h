// OPEN-R shim: the sending end of a connection (a "subject" with its connected observers).
#ifndef AIBO_OPENR_SHIM_OSUBJECT_H
#define AIBO_OPENR_SHIM_OSUBJECT_H

#include <OPENR/ObjcommEvent.h>

class OSubject {
 public:
  constexpr OSubject() = default;
  OSubject(const OSubject&) = delete;
  OSubject& operator=(const OSubject&) = delete;

  // Data for the next NotifyObservers(): a region (shared, not copied) or a small buffer (copied).
  OStatus SetData(RCRegion* region);
  OStatus SetData(const void* data, std::size_t size);
  // Sends the data to every connected observer that has asserted ready.
  OStatus NotifyObservers();

  int endpoint = -1;  // shim kernel bookkeeping
};

#endif
