// The OPEN-R camera image layout of the ERS-7's 208x160 ("H") layer, as facts and constants.
//
// OPEN-R delivers OFbkImageVectorData of type odataFBK_YCrCb_HPF (24). In the H layer the bands
// are interleaved per row: row stride is 6*width bytes; Y at +0, Cr at +width, Cb at +2*width;
// the remaining 3*width bytes hold the high-frequency Y sub-bands (Y_LH, Y_HL, Y_HH, stored offset
// by 128; their exact order is unconfirmed). The last row carries tag bytes (frame counter in
// bytes 0-1, CDT frequencies in bytes 4-11), so its first 16 pixels are not image data.
// Source: ../shared/docs/ers7-target.md. Channel order in this project is always Y, Cb, Cr.
#ifndef AIBO_HAL_OPENR_IMAGE_LAYOUT_H
#define AIBO_HAL_OPENR_IMAGE_LAYOUT_H

#include <cstdint>

namespace aibo::hal::openr {

inline constexpr std::uint32_t kDataTypeYCrCbHpf = 24;  // odataFBK_YCrCb_HPF

enum class Layer : std::uint8_t { kHigh = 0, kMiddle = 1, kLow = 2, kColorDetection = 3 };

// Band ids as OPEN-R numbers them; the number is also the band's slot in a row (offset = id*w).
enum class Band : std::uint8_t { kY = 0, kCr = 1, kCb = 2, kCdt = 3, kYLH = 4, kYHL = 5, kYHH = 6 };

inline constexpr int kWidth = 208;   // H layer
inline constexpr int kHeight = 160;  // H layer
inline constexpr int kBandsPerRow = 6;
inline constexpr int kRowStride = kBandsPerRow * kWidth;  // bytes from one row to the next
inline constexpr int kFrameBytes = kRowStride * kHeight;  // 199,680 bytes
inline constexpr int kYOffset = 0 * kWidth;
inline constexpr int kCrOffset = 1 * kWidth;
inline constexpr int kCbOffset = 2 * kWidth;
inline constexpr int kHighFreqOffset = 3 * kWidth;  // Y_LH, Y_HL, Y_HH follow (order unconfirmed)
inline constexpr int kHighFreqBias = 128;
// Last row: tag bytes, not image data, in its first kTagPixels pixels of every band.
inline constexpr int kTagRow = kHeight - 1;
inline constexpr int kTagPixels = 16;
inline constexpr int kFrameCounterByte = 0;   // little-endian 16-bit counter at bytes 0-1
inline constexpr int kCdtFrequencyByte = 4;   // bytes 4-11 of the tag row

}  // namespace aibo::hal::openr

#endif
