// The programs' shared helpers: atomic output files and CLI count parsing.
#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <pcaprm/apps/atomic_file.hpp>
#include <pcaprm/apps/cli.hpp>

namespace fs = std::filesystem;
using pcaprm::apps::check_count;
using pcaprm::apps::write_file_atomically;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}
// A fresh folder per test case, removed at the end.
struct scratch_folder {
    fs::path dir;
    explicit scratch_folder(const char* name)
        : dir(fs::temp_directory_path() / (std::string("pcaprm_test_") + name)) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~scratch_folder() { fs::remove_all(dir); }
    [[nodiscard]] std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
    }
};
} // namespace

TEST_CASE("write_file_atomically replaces the file and leaves no temporary") {
    scratch_folder s("atomic_ok");
    const auto f = s.dir / "out.json";
    write_file_atomically(f, std::string_view("first\n"));
    CHECK(slurp(f) == "first\n");
    write_file_atomically(f, [](std::ostream& o) { o << "second " << 2 << "\n"; });
    CHECK(slurp(f) == "second 2\n");
    CHECK(s.entries() == 1);
}

TEST_CASE("a writer that fails leaves the old file intact and no temporary") {
    scratch_folder s("atomic_fail");
    const auto f = s.dir / "out.csv";
    write_file_atomically(f, std::string_view("old content\n"));
    CHECK_THROWS_AS(write_file_atomically(f,
                                          [](std::ostream& o) {
                                              o << "half a file";
                                              throw std::runtime_error("planner died");
                                          }),
                    std::runtime_error);
    CHECK(slurp(f) == "old content\n");
    // A stream that goes bad (as on a formatting error) is refused too.
    CHECK_THROWS_AS(write_file_atomically(f, [](std::ostream& o) { o.setstate(std::ios::badbit); }),
                    pcaprm::error);
    CHECK(slurp(f) == "old content\n");
    CHECK(s.entries() == 1);
}

TEST_CASE("a missing folder or a folder as target is reported before any work, by name") {
    scratch_folder s("atomic_folder");
    const auto missing = s.dir / "no_such_folder" / "out.json";
    try {
        pcaprm::apps::check_output_file(missing);
        FAIL("no error");
    } catch (const pcaprm::error& e) {
        CHECK(e.code() == pcaprm::errc::io_error);
        CHECK(std::string(e.what()).find("no_such_folder does not exist") != std::string::npos);
    }
    CHECK_THROWS_AS(write_file_atomically(missing, std::string_view("x")), pcaprm::error);
    CHECK_THROWS_WITH_AS(pcaprm::apps::check_output_file(s.dir), doctest::Contains("not a regular file (a directory)"),
                         pcaprm::error);
    CHECK_NOTHROW(pcaprm::apps::check_output_file("relative_name_in_cwd.json"));
}

TEST_CASE("counts are digits only, in range; no wrap, no empty, no clamp") {
    CHECK(check_count("0", 0, 10).empty());
    CHECK(check_count("10", 0, 10).empty());
    CHECK(check_count("18446744073709551615", 0, UINT64_MAX).empty());
    CHECK(check_count("-1", 0, UINT64_MAX).find("not an integer") != std::string::npos);
    CHECK(check_count("", 0, 10).find("empty value") != std::string::npos);
    CHECK(check_count("18446744073709551616", 0, UINT64_MAX).find("out of range") !=
          std::string::npos);
    CHECK(check_count("11", 0, 10).find("out of range [0, 10]") != std::string::npos);
    CHECK(check_count("0", 1, 10).find("out of range") != std::string::npos);
    CHECK_FALSE(check_count("1e3", 0, 10000).empty());
    CHECK_FALSE(check_count(" 5", 0, 10).empty());
    CHECK_FALSE(check_count("+5", 0, 10).empty());
}

TEST_CASE("count_in rejects a negative seed in a real CLI11 parse") {
    CLI::App app;
    std::uint64_t seed = 7;
    app.add_option("--seed", seed)->check(pcaprm::apps::count_in(0));
    CHECK_THROWS_AS(app.parse(std::vector<std::string>{"-1", "--seed"}), CLI::ValidationError);
    CHECK(seed == 7);
    app.parse(std::vector<std::string>{"42", "--seed"}); // CLI11 takes the vector reversed
    CHECK(seed == 42);
}
