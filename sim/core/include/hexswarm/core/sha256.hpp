#pragma once
// SHA-256 of bytes, as 64 lower-case hex digits (OpenSSL's): what provenance names a file's content by.
#include <string>

namespace hexswarm {

std::string sha256_hex(const std::string& bytes);

}  // namespace hexswarm
