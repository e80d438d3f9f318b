// Base64 (RFC 4648, with padding) for binary data inside JSON documents.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace app {

[[nodiscard]] std::string base64_encode(std::span<const std::uint8_t> bytes);
/// \throw std::invalid_argument on characters outside the alphabet or bad padding.
[[nodiscard]] std::vector<std::uint8_t> base64_decode(const std::string& text);

}  // namespace app
