#include "noc/font/sha256.hpp"

#include "noc/runtime/errors.hpp"

#include <openssl/evp.h>

namespace noc {

Sha256 sha256(const std::uint8_t* data, std::size_t size) {
    Sha256 out{};
    unsigned length = 0;
    if (EVP_Digest(data, size, out.data(), &length, EVP_sha256(), nullptr) != 1 ||
        length != out.size())
        throw Error(ErrorKind::Io, "SHA-256 failed (OpenSSL EVP_Digest)");
    return out;
}

std::string sha256_hex(const Sha256& digest) {
    static const char kHex[] = "0123456789abcdef";
    std::string s;
    for (std::uint8_t b : digest) {
        s += kHex[b >> 4];
        s += kHex[b & 15];
    }
    return s;
}

} // namespace noc
