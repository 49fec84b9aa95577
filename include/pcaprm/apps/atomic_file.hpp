#pragma once
// Output files that are either complete or absent. The programs (demo, benchmarks) write every
// file here: the content goes to a temporary file in the target folder, is flushed to disk, then
// renamed over the target (rename(2) is atomic within a folder). A full disk, a crash or an
// exception in the writer leaves the previous file intact and no temporary behind.
//
// What a name may be (docs/errors.md, "Output files"):
// - a regular file, or a name that does not exist yet in an existing folder: replaced atomically;
// - a symbolic link: followed (to the end of its chain); the file it names is replaced and the
//   link stays. A dangling link's target is created if the target's folder exists;
// - anything else that exists (a character or block device such as /dev/null or /dev/full, a
//   FIFO, a socket, a directory) is refused by check_output_file, before the work that produces
//   the file: renaming over it would destroy it (a device node replaced by a regular file), and
//   writing into it cannot be atomic (a FIFO may also block for ever waiting for a reader). The
//   check uses stat(2) only: it never opens the file, so it never blocks;
// - an empty name, or a name longer than the folder's NAME_MAX, is refused.
// The temporary file is ".tmp-<8 hex digits of a hash of the name>-XXXXXX" (20 bytes): it fits
// wherever the final name fits.
// check_distinct_outputs refuses two outputs naming the same file and an output naming an input.
// POSIX only (mkstemp, fsync, rename).
#include <cerrno>
#include <climits>
#include <concepts>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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
// "a character device", ... for a file type that is not a regular file or a link.
[[nodiscard]] inline const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a file";
}
// Linux's limit on the links followed in one path resolution.
inline constexpr int max_symlinks = 40;

// The file a write to `file` replaces: `file`, or the end of its chain of symbolic links (which
// need not exist). lstat(2) and readlink(2) only: nothing is opened.
[[nodiscard]] inline std::filesystem::path resolve_links(const std::filesystem::path& file) {
    std::filesystem::path p = file;
    for (int hops = 0;; ++hops) {
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        if (hops == max_symlinks)
            throw error(errc::io_error,
                        file.string() +
                            ": more than 40 symbolic links (a loop?): refusing to write");
        std::error_code ec;
        const auto target = std::filesystem::read_symlink(p, ec);
        if (ec) io_failure("cannot read the symbolic link " + p.string(), ec.value());
        p = target.is_absolute() ? target : folder_of(p) / target;
    }
}
// "out.json", or "link.json (a link to out.json)" when the name is a symbolic link.
[[nodiscard]] inline std::string label(const std::filesystem::path& file,
                                       const std::filesystem::path& target) {
    return target == file ? file.string() : file.string() + " (a link to " + target.string() + ")";
}
// 32-bit FNV-1a of the name, in the temporary file's name (which file it was for).
[[nodiscard]] inline std::string name_hash(std::string_view s) {
    std::uint32_t h = 2166136261u;
    for (const char c : s) {
        h ^= static_cast<unsigned char>(c);
        h *= 16777619u;
    }
    char buf[9];
    std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(h));
    return buf;
}

// The checks of check_output_file; returns the file to replace (links followed).
[[nodiscard]] inline std::filesystem::path checked_target(const std::filesystem::path& file) {
    if (file.empty()) throw error(errc::io_error, "output file name is empty");
    const auto target = resolve_links(file);
    const std::string name = label(file, target);
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        throw error(errc::io_error,
                    name + ": not a regular file (" + kind_of(st.st_mode) + "): refusing to write");
    const auto folder = folder_of(target);
    struct stat fst {};
    if (::stat(folder.c_str(), &fst) != 0)
        throw error(errc::io_error,
                    "cannot write " + name + ": folder " + folder.string() + " does not exist");
    if (!S_ISDIR(fst.st_mode))
        throw error(errc::io_error, "cannot write " + name + ": " + folder.string() +
                                        " is not a folder (" + kind_of(fst.st_mode) + ")");
    const std::string base = target.filename().string();
    if (base.empty() || base == "." || base == "..")
        throw error(errc::io_error, name + ": names a folder, not a file: refusing to write");
    long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
    if (name_max <= 0) name_max = NAME_MAX;
    if (base.size() > static_cast<std::size_t>(name_max))
        throw error(errc::io_error, "cannot write " + name + ": the file name is " +
                                        std::to_string(base.size()) + " bytes, the folder allows " +
                                        std::to_string(name_max));
    if (::access(folder.c_str(), W_OK) != 0)
        io_failure("cannot write " + name + " (folder " + folder.string() + ")", errno);
    return target;
}
} // namespace file_detail

// Call before the work that produces the file: the name must be a regular file, a symbolic link
// to one (or to a name that does not exist yet), or a new name, in an existing writable folder
// (see the top of this file). Throws errc::io_error naming the path.
inline void check_output_file(const std::filesystem::path& file) {
    (void)file_detail::checked_target(file);
}

// Replace `file` (or, for a symbolic link, the file it names) by `content` atomically (see above).
inline void write_file_atomically(const std::filesystem::path& file, std::string_view content) {
    const auto target = file_detail::checked_target(file);
    const auto folder = file_detail::folder_of(target);
    std::string tmp =
        (folder / (".tmp-" + file_detail::name_hash(target.filename().string()) + "-XXXXXX"))
            .string();
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0)
        file_detail::io_failure("cannot create a temporary file for " + file.string(), errno);
    const auto fail = [&](const std::string& what) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        file_detail::io_failure(what + " " + file.string(), err);
    };
    // Keep an existing file's permissions; a new one gets 0666 minus the umask, as open(2) would.
    struct stat st {};
    mode_t mode = 0;
    if (::stat(target.c_str(), &st) == 0) {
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
    // The name may have become something else while the content was produced.
    if (::lstat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        ::unlink(tmp.c_str());
        throw error(errc::io_error, file_detail::label(file, target) + ": not a regular file (" +
                                        (S_ISLNK(st.st_mode) ? "a symbolic link created meanwhile"
                                                             : file_detail::kind_of(st.st_mode)) +
                                        "): refusing to write");
    }
    if (::rename(tmp.c_str(), target.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        file_detail::io_failure("cannot rename the temporary file onto " + file.string(), err);
    }
    // Make the rename durable (best effort: some file systems refuse fsync on a folder).
    const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)::fsync(dfd);
        ::close(dfd);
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

// A file named on the command line: the flag ("--out") and the name as given.
struct file_argument {
    std::string flag;
    std::string name;
};

namespace file_detail {
// What identifies a file: its canonical path (links followed, "." and ".." removed; the part
// that does not exist yet kept as written) and, if it exists, its device and inode (hard links,
// bind mounts).
struct file_identity {
    std::filesystem::path canonical;
    std::optional<std::pair<dev_t, ino_t>> inode;
    [[nodiscard]] bool same(const file_identity& o) const {
        if (inode && o.inode) return *inode == *o.inode;
        return canonical == o.canonical;
    }
};
[[nodiscard]] inline file_identity identity_of(const std::string& name) {
    file_identity id;
    const auto target = resolve_links(name);
    std::error_code ec;
    // Absolute first: weakly_canonical leaves a relative name whose first part does not exist
    // relative ("x.json" and "./x.json" would differ).
    const auto absolute = std::filesystem::absolute(target, ec);
    id.canonical = std::filesystem::weakly_canonical(absolute, ec);
    if (ec) id.canonical = absolute.lexically_normal();
    struct stat st {};
    if (::stat(target.c_str(), &st) == 0) id.inode = std::pair{st.st_dev, st.st_ino};
    return id;
}
[[nodiscard]] inline std::string shown(const file_argument& a) {
    return a.flag + " " + (a.name.empty() ? std::string("''") : a.name);
}
} // namespace file_detail

// Call before any work, with the outputs and inputs the command line (and the files it names)
// gave: refuses an output with an empty name (`--out ''`, which would otherwise write nothing,
// silently), two outputs naming the same file (one of them would be lost) and an output naming
// an input (it would be overwritten), each by a message naming both flags and values. Pass only
// the flags that were given (an empty input name is skipped: its reader reports it). Throws
// errc::invalid_parameter.
inline void check_distinct_outputs(const std::vector<file_argument>& outputs,
                                   const std::vector<file_argument>& inputs = {}) {
    using file_detail::shown;
    for (const auto& o : outputs)
        if (o.name.empty())
            throw error(errc::invalid_parameter, o.flag + " '': the output file name is empty");
    std::vector<file_detail::file_identity> out_ids;
    out_ids.reserve(outputs.size());
    for (const auto& o : outputs)
        out_ids.push_back(file_detail::identity_of(o.name));
    for (std::size_t i = 0; i < outputs.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (out_ids[i].same(out_ids[j]))
                throw error(errc::invalid_parameter,
                            shown(outputs[j]) + " and " + shown(outputs[i]) +
                                " name the same file (" + out_ids[i].canonical.string() +
                                "): one would be lost");
    for (const auto& in : inputs) {
        if (in.name.empty()) continue;
        const auto id = file_detail::identity_of(in.name);
        for (std::size_t i = 0; i < outputs.size(); ++i)
            if (out_ids[i].same(id))
                throw error(errc::invalid_parameter, shown(outputs[i]) + " names the input " +
                                                         shown(in) + " (" + id.canonical.string() +
                                                         "): refusing to overwrite it");
    }
}

} // namespace pcaprm::apps
