// The file-access policy of `image` (SvgOptions: base_dir, resource_dirs, allow_external) and
// load_svg's bounded read: which files load, which are refused and why, and that a referenced
// file's text never reaches a message.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "vellum/svg/svg.h"

namespace vellum {
namespace {

namespace fs = std::filesystem;

// A green 10 × 10 SVG image, and a document placing `href` (attribute-quoted with ").
constexpr const char* kInner =
    "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
    "<rect width='10' height='10' fill='green'/></svg>";

std::string document_with(const std::string& href) {
    return "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
           "<image width='10' height='10' href=\"" +
           href + "\"/></svg>";
}

class ImagePolicy : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        root_ = fs::path(VELLUM_TEST_OUT_DIR) / "image_policy" / info->name();
        fs::remove_all(root_);
        doc_ = root_ / "doc";
        outside_ = root_ / "outside";
        fs::create_directories(doc_ / "sub");
        fs::create_directories(outside_);
        write(doc_ / "inner.svg", kInner);
        write(doc_ / "sub" / "inner.svg", kInner);
        write(outside_ / "secret.svg", kInner);
        options_.base_dir = doc_.string();
    }

    static void write(const fs::path& p, const std::string& data) {
        std::ofstream(p, std::ios::binary) << data;
    }

    // The notes of parsing a document that places `href`, and whether the image loaded.
    struct Outcome {
        bool loaded = false;
        std::string notes;
    };
    Outcome place(const std::string& href) const {
        auto doc = parse_svg(document_with(href), options_);
        EXPECT_TRUE(doc.ok()) << (doc.ok() ? "" : doc.error().message);
        Outcome o;
        if (!doc.ok()) return o;
        o.loaded = !doc->scene.root.children.empty();
        for (const Diagnostic& d : doc->diagnostics) o.notes += d.message + "\n";
        return o;
    }

    fs::path root_, doc_, outside_;
    SvgOptions options_;
};

TEST_F(ImagePolicy, TheDocumentsFolderAndBelowLoad) {
    for (const std::string& href : std::vector<std::string>{
             "inner.svg", "sub/inner.svg", "./sub/../inner.svg",
             (doc_ / "sub" / "inner.svg").string(), "file://" + (doc_ / "inner.svg").string()}) {
        const Outcome o = place(href);
        EXPECT_TRUE(o.loaded) << href << ": " << o.notes;
        EXPECT_EQ(o.notes, "") << href;
    }
}

TEST_F(ImagePolicy, AnythingOutsideIsRefusedAfterResolving) {
    fs::create_symlink(outside_ / "secret.svg", doc_ / "link.svg");
    fs::create_directory_symlink(outside_, doc_ / "linked-dir");
    for (const std::string& href : std::vector<std::string>{
             "../outside/secret.svg", "sub/../../outside/secret.svg",
             (outside_ / "secret.svg").string(), "file://" + (outside_ / "secret.svg").string(),
             "link.svg", "linked-dir/secret.svg", "/etc/passwd"}) {
        const Outcome o = place(href);
        EXPECT_FALSE(o.loaded) << href;
        EXPECT_NE(o.notes.find("is outside the document's folder"), std::string::npos)
            << href << ": " << o.notes;
    }
    // A sibling folder whose name starts with the document folder's is outside too.
    fs::create_directories(root_ / "doc-evil");
    write(root_ / "doc-evil" / "x.svg", kInner);
    EXPECT_FALSE(place("../doc-evil/x.svg").loaded);
}

TEST_F(ImagePolicy, ResourceDirsWidenThePolicy) {
    options_.resource_dirs = {outside_.string()};
    fs::create_symlink(outside_ / "secret.svg", doc_ / "link.svg");
    for (const std::string& href : std::vector<std::string>{
             "../outside/secret.svg", (outside_ / "secret.svg").string(), "link.svg"}) {
        const Outcome o = place(href);
        EXPECT_TRUE(o.loaded) << href << ": " << o.notes;
    }
    EXPECT_FALSE(place("/etc/passwd").loaded);  // only those trees
    // A resource folder that does not exist allows nothing.
    options_.resource_dirs = {(root_ / "absent").string()};
    EXPECT_FALSE(place("../outside/secret.svg").loaded);
}

TEST_F(ImagePolicy, ADocumentWithNoFolderReadsOnlyResourceDirs) {
    options_.base_dir.clear();  // as for stdin
    const std::string secret = (outside_ / "secret.svg").string();
    const Outcome none = place(secret);
    EXPECT_FALSE(none.loaded);
    EXPECT_NE(none.notes.find("has no folder"), std::string::npos) << none.notes;
    options_.resource_dirs = {outside_.string()};
    EXPECT_TRUE(place(secret).loaded);
    // --no-external wins over every folder.
    options_.allow_external = false;
    const Outcome off = place(secret);
    EXPECT_FALSE(off.loaded);
    EXPECT_NE(off.notes.find("--no-external"), std::string::npos) << off.notes;
}

TEST_F(ImagePolicy, NonRegularFilesAreNeverOpenedForReading) {
    // A FIFO with no writer blocks a reader forever; a device never ends.
    ASSERT_EQ(::mkfifo((doc_ / "fifo.svg").c_str(), 0600), 0);
    const Outcome fifo = place("fifo.svg");
    EXPECT_FALSE(fifo.loaded);
    EXPECT_NE(fifo.notes.find("is not a regular file"), std::string::npos) << fifo.notes;
    const Outcome dir = place("sub");
    EXPECT_FALSE(dir.loaded);
    EXPECT_NE(dir.notes.find("is a directory"), std::string::npos) << dir.notes;
    options_.resource_dirs = {"/dev"};
    const Outcome zero = place("/dev/zero");
    EXPECT_FALSE(zero.loaded);
    EXPECT_NE(zero.notes.find("is not a regular file"), std::string::npos) << zero.notes;
    const Outcome missing = place("absent.png");
    EXPECT_NE(missing.notes.find("No such file or directory"), std::string::npos) << missing.notes;
}

TEST_F(ImagePolicy, AReferencedFilesTextNeverReachesAMessage) {
    // libxml2 quotes tag names ("Opening and ending tag mismatch: SECRETMARKER ..."), the PNG
    // checks chunk types: neither may show a local file's content.
    write(doc_ / "notes.svg", "<html>\n<SECRETMARKER></html>\n");
    write(doc_ / "notes", "SECRETMARKER password\n");
    write(doc_ / "page.svg", "<SECRETMARKER xmlns='x'/>");
    write(doc_ / "bad.png", std::string("\x89PNG\r\n\x1a\n\x7f\xff\xff\xffSECR", 16));
    for (const std::string& href :
         std::vector<std::string>{"notes.svg", "notes", "page.svg", "bad.png"}) {
        const Outcome o = place(href);
        EXPECT_FALSE(o.loaded) << href;
        EXPECT_NE(o.notes.find(href), std::string::npos) << href << ": " << o.notes;
        EXPECT_EQ(o.notes.find("SECR"), std::string::npos) << href << ": " << o.notes;
    }
    // The position stays: line 2 of notes.svg.
    EXPECT_NE(place("notes.svg").notes.find("notes.svg:2:"), std::string::npos)
        << place("notes.svg").notes;
}

TEST_F(ImagePolicy, NestedImagesKeepTheTopDocumentsPolicy) {
    // sub/nested.svg may reach ../inner.svg (inside the document's folder), not ../../outside.
    write(doc_ / "sub" / "up.svg",
          "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
          "<image width='10' height='10' href='../inner.svg'/></svg>");
    write(doc_ / "sub" / "out.svg",
          "<svg xmlns='http://www.w3.org/2000/svg' width='10' height='10'>"
          "<image width='10' height='10' href='../../outside/secret.svg'/></svg>");
    auto count = [&](const std::string& href) {
        auto doc = parse_svg(document_with(href), options_);
        EXPECT_TRUE(doc.ok());
        // Image group → nested document group → its image group (only when that loaded).
        std::size_t depth = 0;
        const Group* g = doc.ok() ? &doc->scene.root : nullptr;
        while (g != nullptr && !g->children.empty()) {
            ++depth;
            g = std::get_if<Group>(&g->children.front().item);
        }
        return depth;
    };
    EXPECT_GT(count("sub/up.svg"), count("sub/out.svg"));
}

class LoadSvg : public ImagePolicy {};

TEST_F(LoadSvg, ErrorsNameTheFileAndTheReason) {
    const std::string missing = (doc_ / "absent.svg").string();
    auto m = load_svg(missing);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.error().message, missing + ": No such file or directory");
    auto d = load_svg(doc_.string());
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.error().message, doc_.string() + ": is a directory");
    // /dev/zero says it has 0 bytes: the read stops at the limit all the same.
    auto z = load_svg("/dev/zero");
    ASSERT_FALSE(z.ok());
    EXPECT_EQ(z.error().code, ErrorCode::kLimit);
    EXPECT_EQ(z.error().message, "/dev/zero:1:1: document is larger than the 64 MiB limit");
    // A document file sets the folder its images may come from.
    write(doc_ / "doc.svg", document_with("sub/inner.svg"));
    auto ok = load_svg((doc_ / "doc.svg").string());
    ASSERT_TRUE(ok.ok()) << ok.error().message;
    EXPECT_TRUE(ok->diagnostics.empty());
    EXPECT_FALSE(ok->scene.root.children.empty());
    EXPECT_EQ(ok->scene.source.line, 1);  // the root element's position
}

}  // namespace
}  // namespace vellum
