// Tests of the model-file checks that run before and after libtorch reads a network file
// (prediction/data/src/model_file_checks.h): the zip structure of the archive and the metadata.
#include "model_file_checks.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "common/test_data.h"
#include "covnav/core/error.h"

namespace covnav::prediction::detail {
namespace {

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string kModels = COVNAV_TEST_MODELS_DIR;

TEST(ModelFileChecks, CommittedNetworkFilesPassTheArchiveCheck) {
  for (const char* name : {"covnet_all5.pt", "goal_all5.pt", "covnet_cv_eth.pt",
                           "social_lstm_all5.pt", "trajectron_all5.pt", "covnet_mix_all5.pt"}) {
    const std::string path = kModels + "/" + name;
    COVNAV_REQUIRE_FILE(path);
    EXPECT_NO_THROW(checkModelArchiveFile(path)) << name;
  }
}

TEST(ModelFileChecks, TruncatedOrForeignArchivesAreRefusedWithTheFileName) {
  const std::string path = kModels + "/covnet_all5.pt";
  COVNAV_REQUIRE_FILE(path);
  const std::string bytes = readBytes(path);
  // Cut anywhere: the end-of-central-directory record goes, or points outside the file.
  for (std::size_t keep : {std::size_t{0}, std::size_t{3}, std::size_t{40}, bytes.size() / 2,
                           bytes.size() - 30, bytes.size() - 1}) {
    const std::string msg =
        test::errorOf([&] { checkModelArchive("m.pt", std::string_view(bytes).substr(0, keep)); });
    EXPECT_NE(msg.find("m.pt: not a readable covnav model file"), std::string::npos)
        << keep << ": " << msg;
  }
  // A zip header followed by garbage, and a text file.
  EXPECT_NE(test::errorOf([] {
              checkModelArchive("g.pt", "PK\x03\x04 garbage garbage garbage");
            }).find("g.pt: not a readable"),
            std::string::npos);
  EXPECT_NE(test::errorOf([] {
              checkModelArchive("t.pt", "{\"model\": \"covnet\"}");
            }).find("no zip header"),
            std::string::npos);
  // A central directory whose entry count is wrong by one.
  std::string wrong = bytes;
  const std::size_t eocd = wrong.rfind(std::string("PK\x05\x06", 4));
  ASSERT_NE(eocd, std::string::npos);
  wrong[eocd + 10] = static_cast<char>(wrong[eocd + 10] + 1);
  EXPECT_NE(test::errorOf([&] { checkModelArchive("w.pt", wrong); }).find("w.pt"),
            std::string::npos);
  EXPECT_NE(test::errorOf([&] {
              checkModelArchiveFile(kModels + "/no_such_model.pt");
            }).find("model file not found"),
            std::string::npos);
}

TEST(ModelFileChecks, MetadataOfTheRightModelSplitAndGridPasses) {
  const std::string ok =
      R"({"format_version": 1, "model": "covnet", "split": "eth", "dt_s": 0.4,
          "config": {"obs_len": 8, "pred_len": 12, "dt_s": 0.4}})";
  const auto meta = checkModelMeta("m.pt", ok, "covnet", "eth");
  EXPECT_EQ(meta.at("model"), "covnet");
  EXPECT_NO_THROW(checkModelMeta("m.pt", ok, "covnet", ""));
  auto msg = test::errorOf([&] { checkModelMeta("m.pt", ok, "covnet", "hotel"); });
  EXPECT_NE(msg.find("m.pt: trained for split 'eth', expected 'hotel'"), std::string::npos) << msg;
  msg = test::errorOf([&] { checkModelMeta("m.pt", ok, "goal", ""); });
  EXPECT_NE(msg.find("holds model 'covnet', expected 'goal'"), std::string::npos) << msg;
  msg = test::errorOf([] {
    checkModelMeta("m.pt", R"({"format_version": 1, "model": "goal", "config": {"pred_len": 8}})",
                   "goal", "");
  });
  EXPECT_NE(msg.find("metadata field 'config.pred_len' is 8"), std::string::npos) << msg;
}

// Regression: metadata of another JSON type, or fields of the wrong type, used to escape as
// nlohmann::json::type_error (json::value() on an array, a string format_version or a numeric
// model name) instead of covnav::Error naming the file.
TEST(ModelFileChecks, MetadataOfTheWrongShapeGivesCovnavErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[1, 2]", "not a JSON object"},
      {"\"covnet\"", "not a JSON object"},
      {"", "corrupt model metadata"},
      {R"({"format_version": "1", "model": "covnet"})", "model format version \"1\", this build"},
      {R"({"model": "covnet"})", "model format version -1"},
      {R"({"format_version": 1, "model": 7})", "holds model '7'"},
      {R"({"format_version": 1, "model": "covnet", "split": ["eth"]})",
       "trained for split '[\"eth\"]'"},
      {R"({"format_version": 1, "model": "covnet", "split": "eth", "dt_s": "0.4"})",
       "metadata field 'dt_s'"},
  };
  for (const auto& [text, expected] : cases) {
    std::string msg;
    try {
      checkModelMeta("m.pt", text, "covnet", "eth");
    } catch (const Error& e) {
      msg = e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << text << ": not a covnav::Error: " << e.what();
    }
    EXPECT_NE(msg.find("m.pt: "), std::string::npos) << text << ": " << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << text << ": " << msg;
  }
}

}  // namespace
}  // namespace covnav::prediction::detail
