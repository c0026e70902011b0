// The one bounded reader (bounded_read.h): exact reads, the limit whatever the file type says,
// refusals before a byte is read, messages with the file and the reason.

#include "vellum/base/bounded_read.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace vellum {
namespace {

namespace fs = std::filesystem;

class BoundedRead : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::path(VELLUM_TEST_OUT_DIR) / "base" / info->name();
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }

    std::string write(const std::string& name, const std::string& data) {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << data;
        return p.string();
    }

    static bool contains(const std::string& s, const std::string& part) {
        return s.find(part) != std::string::npos;
    }

    fs::path dir_;
};

std::string text_of(const std::vector<std::uint8_t>& bytes) {
    return std::string(bytes.begin(), bytes.end());
}

TEST_F(BoundedRead, ReadsARegularFileWhole) {
    const std::string data(200'000, 'x');  // several chunks
    auto r = read_file_bounded(write("a.txt", data + "end"));
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(text_of(*r), data + "end");
    auto empty = read_file_bounded(write("empty.txt", ""));
    ASSERT_TRUE(empty.ok());
    EXPECT_TRUE(empty->empty());
}

TEST_F(BoundedRead, TheLimitIsExactAndNamed) {
    ReadOptions o;
    o.limit_bytes = 1000;
    const std::string at = write("at.txt", std::string(1000, 'a'));
    const std::string past = write("past.txt", std::string(1001, 'a'));
    auto ok = read_file_bounded(at, o);
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_EQ(ok->size(), 1000u);
    auto over = read_file_bounded(past, o);
    ASSERT_FALSE(over.ok());
    EXPECT_EQ(over.error().code, ErrorCode::kLimit);
    EXPECT_EQ(over.error().message, past + ": larger than the 1000 bytes limit");
    EXPECT_EQ(format_byte_limit(std::size_t{64} << 20), "64 MiB");
    EXPECT_EQ(format_byte_limit(1000), "1000 bytes");
}

TEST_F(BoundedRead, ADeviceThatSaysZeroBytesStopsAtTheLimit) {
    // /dev/zero reports size 0 and never ends: the limit, not the size, must stop the read.
    ReadOptions o;
    o.limit_bytes = std::size_t{1} << 20;
    o.allow_streams = true;
    auto r = read_file_bounded("/dev/zero", o);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kLimit);
    EXPECT_EQ(r.error().message, "/dev/zero: larger than the 1 MiB limit");
    // Without streams allowed a device is not read at all.
    o.allow_streams = false;
    auto refused = read_file_bounded("/dev/zero", o);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().code, ErrorCode::kIo);
    EXPECT_EQ(refused.error().message, "/dev/zero: is not a regular file");
}

TEST_F(BoundedRead, DirectoriesAreRefusedAsDirectories) {
    for (bool streams : {false, true}) {
        ReadOptions o;
        o.allow_streams = streams;
        auto r = read_file_bounded(dir_.string(), o);
        ASSERT_FALSE(r.ok());
        EXPECT_EQ(r.error().code, ErrorCode::kIo);
        EXPECT_EQ(r.error().message, dir_.string() + ": is a directory");
    }
}

TEST_F(BoundedRead, OpenFailuresSayWhy) {
    const std::string missing = (dir_ / "absent.svg").string();
    auto r = read_file_bounded(missing);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kIo);
    EXPECT_EQ(r.error().message, missing + ": No such file or directory");
    // A file used as a folder.
    const std::string file = write("plain.txt", "x");
    auto through = read_file_bounded(file + "/inner");
    ASSERT_FALSE(through.ok());
    EXPECT_EQ(through.error().message, file + "/inner: Not a directory");
    if (::geteuid() != 0) {  // root reads anything whatever its mode bits
        const std::string locked = write("locked.txt", "secret");
        ::chmod(locked.c_str(), 0);
        auto denied = read_file_bounded(locked);
        ASSERT_FALSE(denied.ok());
        EXPECT_EQ(denied.error().message, locked + ": Permission denied");
    }
}

TEST_F(BoundedRead, AFifoWithNoWriterIsRefusedWithoutBlocking) {
    const std::string fifo = (dir_ / "fifo").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    auto r = read_file_bounded(fifo);  // blocks forever if opened before the type check
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, fifo + ": is not a regular file");
}

TEST_F(BoundedRead, AFifoIsReadWhenStreamsAreAllowed) {
    const std::string fifo = (dir_ / "fifo").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // The writer comes after the reader opened: the read must wait for it, not see an empty
    // FIFO.
    std::thread writer([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        std::ofstream(fifo, std::ios::binary) << "<svg/>";
    });
    ReadOptions o;
    o.allow_streams = true;
    auto r = read_file_bounded(fifo, o);
    writer.join();
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(text_of(*r), "<svg/>");
}

TEST_F(BoundedRead, DescriptorsStopAtTheLimitToo) {
    for (const std::size_t limit : {std::size_t{2}, std::size_t{3}}) {
        int fds[2];
        ASSERT_EQ(::pipe(fds), 0);
        ASSERT_EQ(::write(fds[1], "abc", 3), 3);
        ::close(fds[1]);
        auto r = read_fd_bounded(fds[0], limit, "<stdin>");
        ::close(fds[0]);
        if (limit == 3) {
            ASSERT_TRUE(r.ok()) << r.error().message;
            EXPECT_EQ(text_of(*r), "abc");
        } else {
            ASSERT_FALSE(r.ok());
            EXPECT_EQ(r.error().message, "<stdin>: larger than the 2 bytes limit");
        }
    }
    // An endless producer: the read ends at the limit, it does not wait for the end.
    std::signal(SIGPIPE, SIG_IGN);
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    std::thread producer([&] {
        const std::string block(4096, ' ');
        while (::write(fds[1], block.data(), block.size()) > 0) {
        }
        ::close(fds[1]);
    });
    auto r = read_fd_bounded(fds[0], std::size_t{1} << 20, "<stdin>");
    ::close(fds[0]);  // the producer's next write fails (EPIPE: SIGPIPE is ignored above)
    producer.join();
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::kLimit);
}

}  // namespace
}  // namespace vellum
