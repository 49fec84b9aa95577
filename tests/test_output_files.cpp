// Output files (include/pcaprm/apps/atomic_file.hpp; docs/errors.md, "Output files"): what a
// name may be, and the names two flags may not share. Runs as root in CI: no case relies on a
// permission that root ignores.
#include <doctest/doctest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <pcaprm/apps/atomic_file.hpp>

namespace fs = std::filesystem;
using pcaprm::apps::check_distinct_outputs;
using pcaprm::apps::check_output_file;
using pcaprm::apps::file_argument;
using pcaprm::apps::write_file_atomically;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}
// A fresh folder per test case, removed at the end.
struct scratch {
    fs::path dir;
    explicit scratch(const char* name)
        : dir(fs::temp_directory_path() /
              (std::string("pcaprm_out_") + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~scratch() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    [[nodiscard]] std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
    }
};
// The message of the pcaprm::error f throws ("" if none).
template <class F>
std::string error_of(F&& f) {
    try {
        f();
    } catch (const pcaprm::error& e) {
        return e.what();
    }
    return "";
}
bool is_char_device(const char* p) {
    struct stat st {};
    return ::lstat(p, &st) == 0 && S_ISCHR(st.st_mode);
}
bool contains(const std::string& s, const std::string& part) {
    return s.find(part) != std::string::npos;
}
} // namespace

TEST_CASE("output file: a regular file is replaced atomically, its permissions kept") {
    scratch s("regular");
    const auto f = s.dir / "out.json";
    write_file_atomically(f, std::string_view("first\n"));
    fs::permissions(f, fs::perms(0640));
    write_file_atomically(f, std::string_view("second\n"));
    CHECK(slurp(f) == "second\n");
    CHECK(fs::status(f).permissions() == fs::perms(0640));
    CHECK(s.entries() == 1); // no temporary left
}

TEST_CASE("output file: a symbolic link is followed, the file it names replaced, the link kept") {
    scratch s("symlink");
    fs::create_directories(s.dir / "real");
    const auto target = s.dir / "real" / "path.json";
    write_file_atomically(target, std::string_view("old\n"));
    const auto link = s.dir / "link.json";
    fs::create_symlink("real/path.json", link); // relative to the link's folder
    const auto link2 = s.dir / "link2.json";    // a chain: link2 -> link -> real/path.json
    fs::create_symlink("link.json", link2);
    write_file_atomically(link2, std::string_view("new\n"));
    CHECK(fs::is_symlink(link));
    CHECK(fs::is_symlink(link2));
    CHECK(fs::read_symlink(link) == fs::path("real/path.json"));
    CHECK(slurp(target) == "new\n");
    CHECK(std::distance(fs::directory_iterator(s.dir / "real"), {}) == 1); // no temporary
    CHECK(s.entries() == 3);
}

TEST_CASE("output file: a dangling symbolic link creates its target if its folder exists") {
    scratch s("dangling");
    fs::create_directories(s.dir / "sub");
    const auto link = s.dir / "link.json";
    fs::create_symlink(s.dir / "sub" / "new.json", link); // absolute
    CHECK_NOTHROW(check_output_file(link));
    write_file_atomically(link, std::string_view("created\n"));
    CHECK(fs::is_symlink(link));
    CHECK(fs::is_regular_file(s.dir / "sub" / "new.json"));
    CHECK(slurp(s.dir / "sub" / "new.json") == "created\n");
    // Its folder missing: refused before any work, naming the link and the folder.
    const auto bad = s.dir / "bad.json";
    fs::create_symlink("nowhere/new.json", bad);
    const auto m = error_of([&] { check_output_file(bad); });
    CHECK(contains(m, "bad.json (a link to "));
    CHECK(contains(m, "nowhere does not exist"));
    // A loop of links.
    fs::create_symlink("loop_b", s.dir / "loop_a");
    fs::create_symlink("loop_a", s.dir / "loop_b");
    CHECK(contains(error_of([&] { check_output_file(s.dir / "loop_a"); }),
                   "more than 40 symbolic links"));
}

TEST_CASE("output file: /dev/null and /dev/full are refused before any write and stay devices") {
    for (const char* dev : {"/dev/null", "/dev/full"}) {
        CAPTURE(dev);
        REQUIRE(is_char_device(dev));
        const auto m = error_of([&] { check_output_file(dev); });
        // Only if the check refuses it is a write tried (a broken check would replace the node).
        REQUIRE(m == std::string("pcaprm: i/o error: ") + dev +
                         ": not a regular file (a character device): refusing to write");
        CHECK(error_of([&] { write_file_atomically(dev, std::string_view("x\n")); }) == m);
        CHECK(is_char_device(dev));
    }
    // A link to /dev/null is refused the same way, by the link's name.
    scratch s("devlink");
    fs::create_symlink("/dev/null", s.dir / "null.json");
    CHECK(contains(error_of([&] { check_output_file(s.dir / "null.json"); }),
                   "null.json (a link to /dev/null): not a regular file (a character device)"));
    CHECK(is_char_device("/dev/null"));
}

TEST_CASE("output file: a device node of our own (mknod, as root) is kept") {
    scratch s("mknod");
    const auto dev = s.dir / "full";
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) {
        MESSAGE("mknod not permitted here (" << std::strerror(errno) << "): skipped");
        return;
    }
    CHECK(contains(error_of([&] { write_file_atomically(dev, std::string_view("x\n")); }),
                   "not a regular file (a character device)"));
    CHECK(is_char_device(dev.c_str()));
    CHECK(s.entries() == 1);
}

TEST_CASE("output file: a FIFO or a socket is refused without being opened") {
    scratch s("fifo");
    const auto fifo = s.dir / "out.fifo";
    REQUIRE(::mkfifo(fifo.c_str(), 0666) == 0);
    // Never opened: opening a FIFO for writing would block until a reader comes.
    CHECK(error_of([&] { check_output_file(fifo); }) ==
          "pcaprm: i/o error: " + fifo.string() +
              ": not a regular file (a FIFO): refusing to write");
    CHECK(contains(error_of([&] { write_file_atomically(fifo, std::string_view("x\n")); }),
                   "(a FIFO): refusing to write"));
    CHECK(fs::is_fifo(fifo));
    CHECK(s.entries() == 1);

    const auto sock = s.dir / "out.sock";
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    REQUIRE(fd >= 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    REQUIRE(sock.string().size() < sizeof addr.sun_path);
    std::strcpy(addr.sun_path, sock.c_str());
    REQUIRE(::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0);
    CHECK(contains(error_of([&] { write_file_atomically(sock, std::string_view("x\n")); }),
                   "(a socket): refusing to write"));
    CHECK(fs::is_socket(sock));
    ::close(fd);
}

TEST_CASE("output file: a directory is refused by name") {
    scratch s("dir");
    CHECK(error_of([&] { check_output_file(s.dir); }) ==
          "pcaprm: i/o error: " + s.dir.string() +
              ": not a regular file (a directory): refusing to write");
    CHECK(contains(error_of([&] { write_file_atomically(s.dir / "..", std::string_view("x")); }),
                   "(a directory)"));
    CHECK(fs::is_directory(s.dir));
}

TEST_CASE("output file: a 250-byte name works (the temporary's name is short); 256 is refused") {
    scratch s("long");
    const auto f = s.dir / std::string(250, 'a');
    write_file_atomically(f, std::string_view("long\n"));
    CHECK(slurp(f) == "long\n");
    const auto f255 = s.dir / (std::string(250, 'b') + ".json");
    write_file_atomically(f255, std::string_view("255\n"));
    CHECK(slurp(f255) == "255\n");
    CHECK(s.entries() == 2);
    const auto m = error_of([&] { check_output_file(s.dir / std::string(256, 'c')); });
    CHECK(contains(m, "the file name is 256 bytes, the folder allows 255"));
}

TEST_CASE("check_distinct_outputs: two outputs naming the same file are refused, naming both") {
    scratch s("same");
    const std::string a = (s.dir / "a.json").string();
    CHECK_NOTHROW(
        check_distinct_outputs({{"--out", a}, {"--viewer-out", (s.dir / "b.json").string()}}));
    const auto m = error_of([&] { check_distinct_outputs({{"--out", a}, {"--viewer-out", a}}); });
    CHECK(contains(m, "--out " + a + " and --viewer-out " + a + " name the same file"));
    // Spelled differently: "./", "..", a symbolic link, a hard link.
    const std::string dotted = (s.dir / "." / "sub" / ".." / "a.json").string();
    fs::create_directories(s.dir / "sub");
    CHECK(contains(error_of([&] {
                       check_distinct_outputs({{"--out", a}, {"--viewer-out", dotted}});
                   }),
                   "name the same file"));
    fs::create_symlink("a.json", s.dir / "link.json"); // dangling until a.json exists
    CHECK(contains(error_of([&] {
                       check_distinct_outputs(
                           {{"--out", a}, {"--viewer-out", (s.dir / "link.json").string()}});
                   }),
                   "name the same file"));
    write_file_atomically(a, std::string_view("x\n"));
    fs::create_hard_link(a, s.dir / "hard.json");
    CHECK(contains(
        error_of([&] {
            check_distinct_outputs({{"--json", a}, {"--csv", (s.dir / "hard.json").string()}});
        }),
        "--json " + a + " and --csv "));
}

TEST_CASE("check_distinct_outputs: an output naming an input is refused") {
    scratch s("input");
    const auto scene = s.dir / "scene.json";
    write_file_atomically(scene, std::string_view("{}\n"));
    const auto m = error_of([&] {
        check_distinct_outputs({{"--out", scene.string()}}, {{"--scene", scene.string()}});
    });
    CHECK(contains(m, "--out " + scene.string() + " names the input --scene " + scene.string()));
    CHECK(contains(m, "refusing to overwrite it"));
    CHECK(contains(error_of([&] {
                       check_distinct_outputs(
                           {{"--json", "x.json"}, {"--csv", scene.string()}},
                           {{"--merge", "other.json"}, {"--merge", scene.string()}});
                   }),
                   "--csv " + scene.string() + " names the input --merge "));
    // A relative and an absolute spelling of the same file; two spellings of a new one.
    const auto cwd = fs::current_path();
    fs::current_path(s.dir);
    const auto rel = error_of([&] {
        check_distinct_outputs({{"--out", "scene.json"}}, {{"--scene", scene.string()}});
    });
    const auto fresh = error_of([&] {
        check_distinct_outputs({{"--out", "new.json"}, {"--viewer-out", "./new.json"}});
    });
    fs::current_path(cwd);
    CHECK(contains(rel, "names the input"));
    CHECK(contains(fresh, "--out new.json and --viewer-out ./new.json name the same file"));
    CHECK_NOTHROW(check_distinct_outputs({{"--out", (s.dir / "path.json").string()}},
                                         {{"--scene", scene.string()}, {"--urdf", ""}}));
}

TEST_CASE("check_distinct_outputs: an empty output name is refused") {
    CHECK(error_of([] {
              check_distinct_outputs({{"--out", ""}});
          }) == "pcaprm: invalid parameter: --out '': the output file name is empty");
    CHECK(contains(error_of([] {
                       check_distinct_outputs({{"--out", "a.json"}, {"--viewer-out", ""}});
                   }),
                   "--viewer-out ''"));
    CHECK(error_of([] { check_output_file(""); }) ==
          "pcaprm: i/o error: output file name is empty");
}
