#include "vdbmesh/util/file_hash.h"

#include "vdbmesh/util/errors.h"

#include <openssl/evp.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

namespace vdbmesh {

namespace {

void
digestFile(EVP_MD_CTX* ctx, const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open for reading");
    std::vector<char> buffer(1 << 20);
    while (in) {
        in.read(buffer.data(), std::streamsize(buffer.size()));
        if (in.gcount() > 0) EVP_DigestUpdate(ctx, buffer.data(), std::size_t(in.gcount()));
    }
    if (in.bad()) throw InputError(path + ": read error");
}

std::string
hexOf(const unsigned char* digest, unsigned int length)
{
    static const char* hex = "0123456789abcdef";
    std::string out;
    for (unsigned i = 0; i < length; ++i) {
        out += hex[digest[i] >> 4];
        out += hex[digest[i] & 15];
    }
    return out;
}

}  // namespace

std::string
sha256Text(const std::string& bytes)
{
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("SHA-256 is not available");
    return hexOf(digest, length);
}

std::string
sha256File(const std::string& path)
{
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
    if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) {
        throw std::runtime_error("SHA-256 is not available");
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        // A DICOM directory: its regular files in name order, each name then its bytes.
        std::vector<std::string> files;
        for (const auto& e : std::filesystem::directory_iterator(path)) {
            if (e.is_regular_file()) files.push_back(e.path().string());
        }
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            const std::string name = std::filesystem::path(f).filename().string();
            EVP_DigestUpdate(ctx.get(), name.c_str(), name.size() + 1);
            digestFile(ctx.get(), f);
        }
    } else {
        digestFile(ctx.get(), path);
    }
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    EVP_DigestFinal_ex(ctx.get(), digest, &length);
    return hexOf(digest, length);
}

}  // namespace vdbmesh
