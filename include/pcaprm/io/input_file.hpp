#pragma once
// Input files: the one rule for every file pcaprm reads (scene and task files, OBJ and STL
// meshes, URDF and SRDF files; docs/errors.md, "Input files"):
//
//  * the name must be a regular file (a symbolic link is followed). A FIFO, a device, a socket or
//    a directory is refused by name, from stat(2) alone, before anything opens it: opening a
//    FIFO blocks until a writer comes (for ever, if none does), and /dev/zero never ends;
//  * its size is at most the reader's documented limit (input_kind::max_bytes), checked before a
//    byte is read or parsed;
//  * read_input_file then opens it non-blocking and checks the descriptor again (fstat): a file
//    swapped for a FIFO or a device after the stat cannot hang the reader, and one that grew past
//    the limit in between is refused too.
//
//   const std::string text = pcaprm::io::read_input_file("shelf.json", pcaprm::io::scene_input);
//
// Errors are errc::io_error, one line naming the file:
//   shelf.json: not a regular file (a FIFO): refusing to read the scene file
//   big.json: 70000000 bytes, above the 67108864 byte limit for scene files
// No dependency beyond POSIX (open, fstat, read): part of pcaprm::core.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../error.hpp"

namespace pcaprm::io {

// What a reader reads: its name in messages and its size limit.
struct input_kind {
    const char* what;        // "scene file", "mesh file", ...
    std::uint64_t max_bytes; // refused above this, before reading
};

inline constexpr std::uint64_t mebibyte = std::uint64_t{1} << 20;
// A scene file: the largest shipped one is 5 KB; 64 MB is about 500,000 box obstacles.
inline constexpr input_kind scene_input{"scene file", 64 * mebibyte};
// A mesh: a binary STL at the 5,000,000-triangle limit (max_mesh_triangles) is 250 MB.
inline constexpr input_kind mesh_input{"mesh file", 256 * mebibyte};
// URDF and SRDF files (the Panda's are 11 KB and 9 KB).
inline constexpr input_kind urdf_input{"URDF file", 16 * mebibyte};
inline constexpr input_kind srdf_input{"SRDF file", 16 * mebibyte};

namespace input_detail {
// "a FIFO", ... for a file type that is not a regular file.
[[nodiscard]] inline const char* kind_of(mode_t mode) noexcept {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a file";
}
[[noreturn]] inline void fail(const std::string& what) {
    throw error(errc::io_error, what);
}

inline void check_stat(const std::string& file, const struct stat& st, const input_kind& kind) {
    if (!S_ISREG(st.st_mode))
        fail(file + ": not a regular file (" + kind_of(st.st_mode) + "): refusing to read the " +
             kind.what);
    const auto size = static_cast<std::uint64_t>(st.st_size);
    if (size > kind.max_bytes)
        fail(file + ": " + std::to_string(size) + " bytes, above the " +
             std::to_string(kind.max_bytes) + " byte limit for " + kind.what + "s");
}
} // namespace input_detail

// Checks the rule without opening the file; returns its size in bytes. A missing file (or a
// dangling link) is "FILE: KIND missing or not a file"; another stat error names errno's reason.
inline std::uint64_t check_input_file(const std::filesystem::path& path, const input_kind& kind) {
    const std::string file = path.string();
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        const int err = errno;
        if (err == ENOENT || err == ENOTDIR)
            input_detail::fail(file + ": " + kind.what + " missing or not a file");
        input_detail::fail(file + ": cannot read the " + std::string(kind.what) + ": " +
                           std::strerror(err));
    }
    input_detail::check_stat(file, st, kind);
    return static_cast<std::uint64_t>(st.st_size);
}

// The whole file, after check_input_file; the descriptor is opened with O_NONBLOCK and checked
// again with fstat(2), and at most max_bytes are read (a file that grows past it is refused).
[[nodiscard]] inline std::string read_input_file(const std::filesystem::path& path,
                                                 const input_kind& kind) {
    const std::string file = path.string();
    (void)check_input_file(path, kind);
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0)
        input_detail::fail(file + ": cannot read the " + std::string(kind.what) + ": " +
                           std::strerror(errno));
    struct closer {
        int fd;
        ~closer() { ::close(fd); }
    } const guard{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0)
        input_detail::fail(file + ": cannot read the " + std::string(kind.what) + ": " +
                           std::strerror(errno));
    input_detail::check_stat(file, st, kind);
    // One byte more than the size: a read that fills it means the file grew since the stat.
    std::string text;
    text.resize(static_cast<std::size_t>(st.st_size) + 1);
    std::size_t have = 0;
    for (;;) {
        if (have == text.size()) {
            if (have > kind.max_bytes)
                input_detail::fail(file + ": more than " + std::to_string(kind.max_bytes) +
                                   " bytes (it grew while read), above the limit for " + kind.what +
                                   "s");
            text.resize(std::min<std::size_t>(2 * have, kind.max_bytes + 1));
        }
        const ssize_t n = ::read(fd, text.data() + have, text.size() - have);
        if (n < 0) {
            if (errno == EINTR) continue;
            input_detail::fail(file + ": cannot read the " + std::string(kind.what) + ": " +
                               std::strerror(errno));
        }
        if (n == 0) break;
        have += static_cast<std::size_t>(n);
    }
    text.resize(have);
    return text;
}

} // namespace pcaprm::io
