// The committed .idl files are exactly what rosidl_adapter makes of the
// .msg, .srv and .action files beside them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSourceDir = VEER_INTERFACES_SOURCE_DIR;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every file below the source folder at <pkg>/<subfolder>/*<extension>.
std::vector<fs::path> interface_files(const std::string& subfolder, const std::string& extension) {
  std::vector<fs::path> found;
  for (const auto& package : fs::directory_iterator(kSourceDir)) {
    const fs::path folder = package.path() / subfolder;
    if (!package.is_directory() || !fs::is_directory(folder)) {
      continue;
    }
    for (const auto& file : fs::directory_iterator(folder)) {
      if (file.path().extension() == extension) {
        found.push_back(fs::relative(file.path(), kSourceDir));
      }
    }
  }
  return found;
}

std::vector<fs::path> definition_files() {
  std::vector<fs::path> files = interface_files("msg", ".msg");
  const std::vector<fs::path> services = interface_files("srv", ".srv");
  files.insert(files.end(), services.begin(), services.end());
  const std::vector<fs::path> actions = interface_files("action", ".action");
  files.insert(files.end(), actions.begin(), actions.end());
  return files;
}

class IdlForm : public ::testing::Test {
 protected:
  // Runs rosidl_adapter on every .msg, .srv and .action into a fresh folder.
  static void SetUpTestSuite() {
    output_ = fs::path(VEER_INTERFACES_TEST_TMP) / ("idl_form_" + std::to_string(::getpid()));
    fs::remove_all(output_);
    fs::create_directories(output_);
    std::ostringstream command;
    command << "'" << VEER_IDL_PYTHON << "' -B '"
            << (kSourceDir / "tools" / "msg_to_idl.py").string() << "' --root '"
            << kSourceDir.string() << "' --output-dir '" << output_.string() << "' > '"
            << (output_ / "log.txt").string() << "' 2>&1";
    status_ = std::system(command.str().c_str());
  }

  static void TearDownTestSuite() { fs::remove_all(output_); }

  static fs::path output_;
  static int status_;
};

fs::path IdlForm::output_;
int IdlForm::status_ = -1;

TEST_F(IdlForm, RosidlAdapterRuns) { EXPECT_EQ(status_, 0) << read_file(output_ / "log.txt"); }

TEST_F(IdlForm, EveryCommittedIdlIsWhatRosidlAdapterMakes) {
  ASSERT_EQ(status_, 0) << read_file(output_ / "log.txt");
  const std::vector<fs::path> sources = definition_files();
  ASSERT_GE(sources.size(), 55u);
  for (const fs::path& source : sources) {
    const fs::path idl = fs::path(source).replace_extension(".idl");
    ASSERT_TRUE(fs::exists(kSourceDir / idl)) << idl << " is not committed";
    ASSERT_TRUE(fs::exists(output_ / idl)) << "rosidl_adapter made no " << idl;
    EXPECT_EQ(read_file(kSourceDir / idl), read_file(output_ / idl))
        << idl << " differs from rosidl_adapter's output; regenerate it with"
        << " /usr/bin/python3 tools/msg_to_idl.py --root .";
  }
}

TEST_F(IdlForm, EveryCommittedIdlHasItsSource) {
  std::set<fs::path> expected;
  for (const fs::path& source : definition_files()) {
    expected.insert(fs::path(source).replace_extension(".idl"));
  }
  std::vector<fs::path> committed = interface_files("msg", ".idl");
  const std::vector<fs::path> services = interface_files("srv", ".idl");
  committed.insert(committed.end(), services.begin(), services.end());
  const std::vector<fs::path> actions = interface_files("action", ".idl");
  committed.insert(committed.end(), actions.begin(), actions.end());
  for (const fs::path& idl : committed) {
    EXPECT_EQ(expected.count(idl), 1u) << idl << " has no .msg, .srv or .action beside it";
  }
}

}  // namespace
