// OPEN-R shim: the data records of OPEN-R's vector messages (image, sensor, command), with the
// field names and OPEN-R data type numbers of the public API. Every vector is a header
// (ODataVectorInfo), an array of per-item infos, and per-item data found at info.dataOffset bytes
// from the start of the vector.
#ifndef AIBO_OPENR_SHIM_ODATAFORMATS_H
#define AIBO_OPENR_SHIM_ODATAFORMATS_H

#include <OPENR/OPENR.h>

typedef longword ODataType;
const ODataType odataACCELERATION = 9;
const ODataType odataJOINT_VALUE = 18;
const ODataType odataFBK_YCrCb = 19;
const ODataType odataFBK_YCrCb_HPF = 24;
const ODataType odataJOINT_COMMAND2 = 259;
const ODataType odataCOMMAND_VECTOR = 1024;
const ODataType odataSENSOR_FRAME_VECTOR = 1025;
const ODataType odataFBKIMAGE_VECTOR = 1027;

const std::size_t odataOPTIONAL_MAX = 128;

struct ODataVectorInfo {
  MemoryRegionID memRegionID;
  void* physAddr;
  std::size_t offset;
  std::size_t totalSize;
  ODataType type;
  std::size_t infoOffset;
  std::size_t infoSize;
  std::size_t maxNumData;
  std::size_t numData;
  OVRSyncKey syncKey;
  longword wait;
  std::size_t optOffset;
  std::size_t optSize;
  longword padding[3];
  byte optional[odataOPTIONAL_MAX];
};

namespace openr_shim {
// The i-th record of an array that starts at `first` (OPEN-R vectors are variable-length).
template <typename T>
T* nth(T* first, int i) {
  return static_cast<T*>(static_cast<void*>(static_cast<byte*>(static_cast<void*>(first)) +
                                            static_cast<std::size_t>(i) * sizeof(T)));
}
template <typename T>
T* at_offset(ODataVectorInfo* base, std::size_t offset) {
  return static_cast<T*>(static_cast<void*>(static_cast<byte*>(static_cast<void*>(base)) + offset));
}
}  // namespace openr_shim

// ---- commands ----
const std::size_t ocommandMAX_FRAMES = 16;

struct OCommandValue {
  slongword value[2];
};

struct OJointCommandValue2 {
  slongword value;  // micro-radians
  slongword padding;
};

struct OCommandInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;
  std::size_t numFrames;
  std::size_t frameSize;
  std::size_t dataOffset;
  std::size_t dataSize;
  longword padding[1];

  void Set(ODataType t, OPrimitiveID id, std::size_t nframes) {
    type = t;
    primitiveID = id;
    numFrames = nframes;
  }
};

struct OCommandData {
  OCommandValue value[ocommandMAX_FRAMES];
};

struct OCommandVectorData {
  ODataVectorInfo vectorInfo;
  OCommandInfo info[1];

  void SetNumData(std::size_t n) { vectorInfo.numData = n; }
  OCommandInfo* GetInfo(int index) { return openr_shim::nth(&info[0], index); }
  OCommandData* GetData(int index) {
    return openr_shim::at_offset<OCommandData>(&vectorInfo, GetInfo(index)->dataOffset);
  }
};

// ---- sensor frames ----
const std::size_t osensorframeMAX_FRAMES = 16;
const word osensorframeINVALID_SIGNAL = 0xffff;

struct OSensorValue {  // 16 bytes
  slongword value;
  word signal;
  word padding[5];
};

struct OJointValue {  // 16 bytes, overlays OSensorValue for joints
  slongword value;  // micro-radians
  word signal;
  sword pwmDuty;
  slongword refValue;
  word refSignal;
  word padding[1];
};

struct OSensorFrameInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;  // number of the first frame in this buffer
  std::size_t numFrames;
  std::size_t frameSize;
  std::size_t dataOffset;
  std::size_t dataSize;
  longword padding[1];
};

struct OSensorFrameData {
  OSensorValue frame[osensorframeMAX_FRAMES];
};

struct OSensorFrameVectorData {
  ODataVectorInfo vectorInfo;
  OSensorFrameInfo info[1];

  void SetNumData(std::size_t n) { vectorInfo.numData = n; }
  OSensorFrameInfo* GetInfo(int index) { return openr_shim::nth(&info[0], index); }
  OSensorFrameData* GetData(int index) {
    return openr_shim::at_offset<OSensorFrameData>(&vectorInfo, GetInfo(index)->dataOffset);
  }
};

// ---- camera images ----
struct OFbkImageInfo {
  ODataType type;
  OPrimitiveID primitiveID;
  longword frameNumber;
  std::size_t dataOffset;
  std::size_t dataSize;
  std::size_t width;
  std::size_t height;
  std::size_t padding[1];
};

struct OFbkImageVectorData {
  ODataVectorInfo vectorInfo;
  OFbkImageInfo info[1];

  OFbkImageInfo* GetInfo(int index) { return openr_shim::nth(&info[0], index); }
  byte* GetData(int index) {
    return openr_shim::at_offset<byte>(&vectorInfo, GetInfo(index)->dataOffset);
  }
};

typedef int OFbkImageLayer;
const OFbkImageLayer ofbkimageLAYER_H = 0;
const OFbkImageLayer ofbkimageLAYER_M = 1;
const OFbkImageLayer ofbkimageLAYER_L = 2;
const OFbkImageLayer ofbkimageLAYER_C = 3;

#endif
