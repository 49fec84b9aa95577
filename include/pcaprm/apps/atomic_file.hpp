#pragma once
// Output files that are either complete or absent. The programs (demo, benchmarks) write every
// file here: the content goes to a temporary file in the target folder, is flushed to disk, then
// renamed over the target (rename(2) is atomic within a folder). A full disk, a crash or an
// exception in the writer leaves the previous file intact and no temporary behind.
// POSIX only (mkstemp, fsync, rename).
#include <cerrno>
#include <concepts>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../error.hpp"

namespace pcaprm::apps {

namespace file_detail {
[[nodiscard]] inline std::filesystem::path folder_of(const std::filesystem::path& file) {
    const auto parent = file.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}
[[noreturn]] inline void io_failure(const std::string& what, int err) {
    throw error(errc::io_error, what + ": " + std::strerror(err));
}
} // namespace file_detail

// Call before the work that produces the file: the folder must exist and be writable, and the
// target must not be a folder. Throws errc::io_error naming the path.
inline void check_output_file(const std::filesystem::path& file) {
    if (file.empty()) throw error(errc::io_error, "output file name is empty");
    const auto folder = file_detail::folder_of(file);
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
        throw error(errc::io_error, "cannot write " + file.string() + ": folder " +
                                        folder.string() + " does not exist");
    if (std::filesystem::is_directory(file, ec))
        throw error(errc::io_error, "cannot write " + file.string() + ": it is a folder");
    if (::access(folder.c_str(), W_OK) != 0)
        file_detail::io_failure("cannot write " + file.string() + " (folder " + folder.string() + ")",
                           errno);
}

// Replace `file` by `content` atomically (see above).
inline void write_file_atomically(const std::filesystem::path& file, std::string_view content) {
    check_output_file(file);
    std::string tmp =
        (file_detail::folder_of(file) / ("." + file.filename().string() + ".tmp-XXXXXX")).string();
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) file_detail::io_failure("cannot create a temporary file for " + file.string(), errno);
    const auto fail = [&](const std::string& what) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        file_detail::io_failure(what + " " + file.string(), err);
    };
    // Keep an existing file's permissions; a new one gets 0666 minus the umask, as open(2) would.
    struct stat st {};
    mode_t mode = 0;
    if (::stat(file.c_str(), &st) == 0) {
        mode = st.st_mode & 07777;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    if (::fchmod(fd, mode) != 0) fail("cannot set the permissions of");
    for (std::size_t done = 0; done < content.size();) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail("cannot write (disk full?)");
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) fail("cannot flush");
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        file_detail::io_failure("cannot close " + file.string(), err);
    }
    if (::rename(tmp.c_str(), file.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        file_detail::io_failure("cannot rename the temporary file onto " + file.string(), err);
    }
}

// The same, with the content produced by write(std::ostream&); if write throws, nothing is
// written and the exception propagates.
template <class Writer>
requires std::invocable<Writer&, std::ostream&>
void write_file_atomically(const std::filesystem::path& file, Writer&& write) {
    std::ostringstream out;
    write(static_cast<std::ostream&>(out));
    if (!out) throw error(errc::io_error, "cannot format the content of " + file.string());
    write_file_atomically(file, std::string_view(out.view()));
}

} // namespace pcaprm::apps
