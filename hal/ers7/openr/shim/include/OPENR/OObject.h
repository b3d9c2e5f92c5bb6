// OPEN-R shim: the base of every OPEN-R object; the system calls these four at load, start,
// stop and unload. (The shim's destructor is protected and non-virtual: no heap in firmware.)
#ifndef AIBO_OPENR_SHIM_OOBJECT_H
#define AIBO_OPENR_SHIM_OOBJECT_H

#include <OPENR/OPENR.h>

class OObject {
 public:
  OObject(const OObject&) = delete;
  OObject& operator=(const OObject&) = delete;
  virtual OStatus DoInit(const OSystemEvent& event) = 0;
  virtual OStatus DoStart(const OSystemEvent& event) = 0;
  virtual OStatus DoStop(const OSystemEvent& event) = 0;
  virtual OStatus DoDestroy(const OSystemEvent& event) = 0;

 protected:
  constexpr OObject() = default;
  ~OObject() = default;
};

#endif
