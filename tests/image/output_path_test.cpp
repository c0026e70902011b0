// How outputs are written (output_path.h): regular files replaced atomically with their mode
// kept, symlinks followed, devices and FIFOs written through, bad paths refused with reasons.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "vellum/image/output_path.h"
#include "vellum/image/png.h"

namespace vellum {
namespace {

namespace fs = std::filesystem;

class OutputPath : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(VELLUM_TEST_OUT_DIR) / "output_path" / info->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    static std::string slurp(const fs::path& p) {
        std::ifstream in(p, std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    static bool is_png(const fs::path& p) { return slurp(p).rfind("\x89PNG\r\n\x1a\n", 0) == 0; }

    Pixmap image_ = Pixmap(3, 2);
    fs::path dir_;
};

TEST_F(OutputPath, ARegularFileIsReplacedAndKeepsItsMode) {
    const fs::path p = dir_ / "out.png";
    std::ofstream(p) << "old";
    fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    ASSERT_TRUE(write_png(image_, p.string()).ok());
    EXPECT_TRUE(is_png(p));
    EXPECT_EQ(fs::status(p).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    // No temporary sibling is left.
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(OutputPath, SymlinksAreFollowedAndStay) {
    std::ofstream(dir_ / "target.png") << "old";
    fs::create_symlink("target.png", dir_ / "link.png");
    fs::create_symlink("link.png", dir_ / "chain.png");
    ASSERT_TRUE(write_png(image_, (dir_ / "chain.png").string()).ok());
    EXPECT_TRUE(fs::is_symlink(dir_ / "link.png"));
    EXPECT_TRUE(fs::is_symlink(dir_ / "chain.png"));
    EXPECT_TRUE(is_png(dir_ / "target.png"));
    // A dangling link: its target is made where it points.
    fs::create_directories(dir_ / "sub");
    fs::create_symlink("sub/new.png", dir_ / "dangling.png");
    ASSERT_TRUE(write_png(image_, (dir_ / "dangling.png").string()).ok());
    EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.png"));
    EXPECT_TRUE(is_png(dir_ / "sub" / "new.png"));
}

TEST_F(OutputPath, DevicesAndFifosAreWrittenThrough) {
    ASSERT_TRUE(write_png(image_, "/dev/null").ok());
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/null")));
    const fs::path fifo = dir_ / "out.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] { got = slurp(fifo); });
    const Status st = write_png(image_, fifo.string());
    reader.join();
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
    EXPECT_EQ(got.rfind("\x89PNG\r\n\x1a\n", 0), 0u);
    // A device that refuses the bytes: the reason, and the device stays.
    const Status full = write_png(image_, "/dev/full");
    ASSERT_FALSE(full.ok());
    EXPECT_EQ(full.error().message, "/dev/full: write failed: No space left on device");
    EXPECT_TRUE(fs::is_character_file(fs::symlink_status("/dev/full")));
}

TEST_F(OutputPath, BadPathsAreRefusedWithTheReason) {
    const std::string missing = (dir_ / "no" / "such" / "x.png").string();
    const Status m = check_output_path(missing);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().message, missing + ": cannot create a file in '" +
                                     (dir_ / "no" / "such").string() +
                                     "': No such file or directory");
    // write_png says the same, and writes nothing.
    ASSERT_FALSE(write_png(image_, missing).ok());
    EXPECT_FALSE(fs::exists(dir_ / "no"));
    const Status d = check_output_path(dir_.string());
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.error().message, dir_.string() + ": is a directory");
    fs::create_symlink("b", dir_ / "a");
    fs::create_symlink("a", dir_ / "b");
    const Status loop = check_output_path((dir_ / "a").string());
    ASSERT_FALSE(loop.ok());
    EXPECT_EQ(loop.error().message, (dir_ / "a").string() + ": Too many levels of symbolic links");
    std::ofstream(dir_ / "plain") << "x";
    const Status through = check_output_path((dir_ / "plain" / "x.png").string());
    ASSERT_FALSE(through.ok());
    EXPECT_EQ(through.error().message, (dir_ / "plain" / "x.png").string() + ": Not a directory");
    EXPECT_TRUE(check_output_path("-").ok());
    EXPECT_TRUE(check_output_path((dir_ / "new.png").string()).ok());
    EXPECT_FALSE(fs::exists(dir_ / "new.png"));  // checking writes nothing
}

}  // namespace
}  // namespace vellum
