// External files: a uri is percent-decoded, resolved (".." and symlinks) and must stay inside the
// model's folder before anything is opened or stat'ed. A refused uri gets the same message whether
// or not its target exists, and the target is never opened (watched with inotify).
#include <gtest/gtest.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <stb_image_write.h>

#include "gltf_test_util.hpp"
#include "skitter/assets/gltf_loader.hpp"

namespace skitter::assets {
namespace {

namespace fs = std::filesystem;

// Counts opens and reads of files in one folder from the moment it is made.
class OpenWatch {
 public:
  explicit OpenWatch(const fs::path& dir) : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    EXPECT_GE(fd_, 0);
    EXPECT_GE(inotify_add_watch(fd_, dir.c_str(), IN_OPEN | IN_ACCESS), 0);
  }
  ~OpenWatch() { close(fd_); }
  OpenWatch(const OpenWatch&) = delete;
  OpenWatch& operator=(const OpenWatch&) = delete;

  // Events since the watch started (or the last call), as "name" per open or read.
  std::vector<std::string> events() {
    std::vector<std::string> out;
    alignas(inotify_event) std::array<char, 4096> buf;
    for (;;) {
      const ssize_t n = read(fd_, buf.data(), buf.size());
      if (n <= 0) break;
      for (ssize_t at = 0; at < n;) {
        const auto* ev = reinterpret_cast<const inotify_event*>(buf.data() + at);
        out.emplace_back(ev->len > 0 ? ev->name : "(folder)");
        at += static_cast<ssize_t>(sizeof(inotify_event) + ev->len);
      }
    }
    return out;
  }

 private:
  int fd_;
};

// root/outside/{secret.bin,secret.png} beside root/a/b/model/, so "../../../outside/secret.bin"
// from the model's folder names the secret.
class GltfLoaderPaths : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = test::fresh_temp_dir("paths_" + name);
    outside_ = root_ / "outside";
    model_dir_ = root_ / "a" / "b" / "model";
    fs::create_directories(outside_);
    fs::create_directories(model_dir_);
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::ofstream(outside_ / "secret.bin", std::ios::binary)
        .write(reinterpret_cast<const char*>(positions), 36);
    const unsigned char pixels[4] = {1, 2, 3, 255};
    ASSERT_NE(stbi_write_png((outside_ / "secret.png").c_str(), 1, 1, 4, pixels, 4), 0);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A triangle whose buffer is `uri` with `byte_length`.
  std::string buffer_model(const std::string& uri, int byte_length = 36) const {
    return R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + std::to_string(byte_length) +
           R"(,"uri":")" + uri +
           R"("}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
           R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
           R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}]})";
  }
  std::string image_model(const std::string& uri) const {
    return R"({"asset":{"version":"2.0"},"images":[{"uri":")" + uri + R"("}]})";
  }

  // Writes `json` as the model file, loads it and returns the error it must give.
  LoadError refusal(const std::string& json) const {
    std::ofstream(model_dir_ / "model.gltf") << json;
    try {
      (void)load_gltf(model_dir_ / "model.gltf");
    } catch (const LoadError& e) {
      return e;
    }
    ADD_FAILURE() << "accepted: " << json.substr(0, 200);
    return LoadError("", "", "");
  }

  fs::path root_;
  fs::path outside_;
  fs::path model_dir_;
};

TEST_F(GltfLoaderPaths, DotDotInABufferUriIsRefusedAndNothingOutsideIsOpened) {
  OpenWatch watch(outside_);
  for (const std::string uri :
       {"../../../outside/secret.bin", "%2e%2e/%2e%2e/%2e%2e/outside/secret.bin",
        "%2E%2E%2F%2E%2E%2F%2E%2E%2Foutside%2Fsecret.bin", "sub/../../../../outside/secret.bin",
        "./../.././../outside/./secret.bin"}) {
    const LoadError e = refusal(buffer_model(uri));
    EXPECT_EQ(e.json_pointer(), "/buffers/0/uri") << uri;
    EXPECT_EQ(e.reason(), "buffer uri '" + uri + "' points outside the model's folder") << uri;
  }
  EXPECT_EQ(watch.events(), std::vector<std::string>{});
}

TEST_F(GltfLoaderPaths, RefusalDoesNotTellWhetherTheTargetExistsOrItsSize) {
  const LoadError exists = refusal(buffer_model("../../../outside/secret.bin"));
  const LoadError exists_wrong_length = refusal(buffer_model("../../../outside/secret.bin", 999));
  const LoadError missing = refusal(buffer_model("../../../outside/nothing.bin"));
  EXPECT_EQ(exists.reason(),
            "buffer uri '../../../outside/secret.bin' points outside the "
            "model's folder");
  EXPECT_EQ(exists_wrong_length.reason(), exists.reason());
  EXPECT_EQ(missing.reason(),
            "buffer uri '../../../outside/nothing.bin' points outside the model's folder");
  EXPECT_EQ(missing.json_pointer(), exists.json_pointer());
}

TEST_F(GltfLoaderPaths, ImageUriOutsideIsRefusedBeforeItIsOpened) {
  OpenWatch watch(outside_);
  for (const std::string uri : {"../../../outside/secret.png", "../../../../../../../../etc/passwd",
                                "%2e%2e/%2e%2e/%2e%2e/outside/secret.png"}) {
    const LoadError e = refusal(image_model(uri));
    EXPECT_EQ(e.json_pointer(), "/images/0/uri") << uri;
    EXPECT_EQ(e.reason(), "image uri '" + uri + "' points outside the model's folder") << uri;
  }
  EXPECT_EQ(watch.events(), std::vector<std::string>{});
}

TEST_F(GltfLoaderPaths, SymlinksLeavingTheFolderAreRefused) {
  fs::create_symlink(outside_ / "secret.bin", model_dir_ / "link.bin");
  fs::create_directory_symlink("../../../outside", model_dir_ / "out");
  OpenWatch watch(outside_);
  for (const std::string uri : {"link.bin", "out/secret.bin", "out/nothing.bin"}) {
    const LoadError e = refusal(buffer_model(uri));
    EXPECT_EQ(e.json_pointer(), "/buffers/0/uri") << uri;
    EXPECT_EQ(e.reason(), "buffer uri '" + uri + "' points outside the model's folder") << uri;
  }
  EXPECT_EQ(watch.events(), std::vector<std::string>{});
}

TEST_F(GltfLoaderPaths, AbsolutePathsAndOtherSchemesAreRefused) {
  OpenWatch watch(outside_);
  const std::string absolute = (outside_ / "secret.bin").string();
  std::string encoded;  // the absolute path with every '/' percent-encoded
  for (const char c : absolute) encoded += c == '/' ? std::string("%2F") : std::string(1, c);
  for (const std::string& uri : {absolute, encoded}) {
    const LoadError e = refusal(buffer_model(uri));
    EXPECT_EQ(e.json_pointer(), "/buffers/0/uri");
    EXPECT_EQ(e.reason(), "buffer uri '" + uri + "' is an absolute path (only relative paths " +
                              "inside the model's folder and data URIs are allowed)");
  }
  for (const std::string& uri : {"file://" + absolute, std::string("http://example.com/a.bin")}) {
    const LoadError e = refusal(buffer_model(uri));
    EXPECT_EQ(e.json_pointer(), "/buffers/0/uri");
    EXPECT_EQ(e.reason(), "buffer uri '" + uri + "' has a scheme (only relative paths inside " +
                              "the model's folder and data URIs are allowed)");
  }
  EXPECT_EQ(watch.events(), std::vector<std::string>{});
}

TEST_F(GltfLoaderPaths, FilesInsideTheFolderStillLoad) {
  fs::create_directories(model_dir_ / "sub dir");
  fs::copy_file(outside_ / "secret.bin", model_dir_ / "sub dir" / "tri.bin");
  fs::create_symlink("sub dir/tri.bin", model_dir_ / "alias.bin");  // stays inside: allowed
  for (const std::string uri : {"sub%20dir/tri.bin", "./sub dir/../sub dir/tri.bin", "alias.bin"}) {
    std::ofstream(model_dir_ / "model.gltf") << buffer_model(uri);
    const Model m = load_gltf(model_dir_ / "model.gltf");
    ASSERT_EQ(m.meshes.size(), 1u) << uri;
    EXPECT_EQ(m.meshes[0].primitives[0].positions[1], glm::vec3(1, 0, 0)) << uri;
  }
}

TEST_F(GltfLoaderPaths, MissingOrWrongSizedFileInsideTheFolderIsNamed) {
  const LoadError missing = refusal(buffer_model("nothing.bin"));
  EXPECT_EQ(missing.json_pointer(), "/buffers/0/uri");
  EXPECT_EQ(missing.reason(), "missing buffer: 'nothing.bin' is missing or not a regular file");
  fs::copy_file(outside_ / "secret.bin", model_dir_ / "tri.bin");
  const LoadError wrong = refusal(buffer_model("tri.bin", 40));
  EXPECT_EQ(wrong.json_pointer(), "/buffers/0/byteLength");
  EXPECT_EQ(wrong.reason(), "byteLength 40 differs from the data size 36");
}

TEST(GltfLoaderPathsMemory, NoFolderMeansNoExternalFiles) {
  try {
    (void)test::load_text(
        R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"uri":"x.bin"}]})", "mem.gltf");
    FAIL() << "accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.json_pointer(), "/buffers/0/uri");
    EXPECT_EQ(e.reason(),
              "buffer uri 'x.bin' names a file, but the model has no folder (it was "
              "loaded from memory)");
  }
}

}  // namespace
}  // namespace skitter::assets
