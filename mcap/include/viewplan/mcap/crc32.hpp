// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as MCAP checks its chunks, data
// section and summary with it, and as zlib's crc32() computes it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace viewplan::mcap {

/// The CRC of `size` bytes at `data` continuing `crc` (the CRC of what came before; 0 to
/// start): Crc32(b, Crc32(a, 0)) equals the CRC of a followed by b.
std::uint32_t Crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace viewplan::mcap
