// Bad case and tire files: each ends with ONE InputError whose message names the file, the line,
// the key, the value given and what is accepted. The expected fragments are the message text the
// user sees, so a change of wording is a deliberate change of these tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "case_test_support.hpp"
#include "core/case.hpp"
#include "core/error.hpp"

namespace tpn::core {
namespace {

using testing::CaseFolder;

struct BadCase {
  std::string name;
  std::string body;                    // the whole case file
  int line;                            // expected line in "case.toml:LINE:" (0: no line)
  std::vector<std::string> fragments;  // each must appear in the message
};

void PrintTo(const BadCase& bad, std::ostream* os) {
  *os << bad.name;
}

const std::string kTire = "[tire]\nfile = \"tire.toml\"\n";

std::vector<BadCase> BadCases() {
  return {
      {"UnknownKeySuggestsClosest",
       kTire + "[operating]\nspeeed_kmh = 70\n",
       4,
       {"key 'operating.speeed_kmh' = 70", "unknown key in [operating]",
        "did you mean 'speed_kmh'"}},
      {"WrongUnitSuggestsTheUnit",
       kTire + "[operating]\nspeed_ms = 19.4\n",
       4,
       {"operating.speed_ms", "wrong unit?", "did you mean 'speed_kmh' (in km/h)"}},
      {"KeyWithoutUnit", kTire + "[tire]\n", 0, {"malformed TOML"}},
      {"MissingUnitSuffix",
       kTire + "[operating]\nload = 3000\n",
       4,
       {"operating.load", "did you mean 'load_N' (in N)"}},
      {"UnknownSection",
       kTire + "[operatng]\nspeed_kmh = 70\n",
       3,
       {"key 'operatng'", "unknown section", "did you mean [operating]?"}},
      {"SpeedOutOfRange",
       kTire + "[operating]\nspeed_kmh = 500\n",
       4,
       {"key 'operating.speed_kmh' = 500", "out of range", "accepted: 0 to 200 km/h"}},
      {"NegativeLoad",
       kTire + "[operating]\nload_N = -3000\n",
       4,
       {"operating.load_N", "= -3000", "out of range", "100 to 20000 N"}},
      {"InfiniteLoad",
       kTire + "[operating]\nload_N = inf\n",
       4,
       {"operating.load_N", "= inf", "out of range"}},
      {"FrictionNotANumber",
       kTire + "[operating]\nfriction = \"high\"\n",
       4,
       {"operating.friction", "\"high\"", "wrong type", "accepted: a number, 0 to 2"}},
      {"ThreadsNotWhole",
       kTire + "[run]\nthreads = 1.5\n",
       4,
       {"run.threads", "= 1.5", "wrong type", "a whole number"}},
      {"TurningMisspelt",
       kTire + "[operating]\nturning = \"lft\"\n",
       4,
       {"operating.turning", "\"lft\"", "not one of the accepted choices",
        "one of \"straight\", \"left\", \"right\"", "did you mean \"left\"?"}},
      {"RadiusWhileStraight",
       kTire + "[operating]\nturning_radius_m = 80\n",
       4,
       {"operating.turning_radius_m", "= 80.0",
        "only applies when turning = \"left\" or \"right\""}},
      {"GrooveOnSmoothRoad",
       kTire + "[pavement]\ngroove_depth_mm = 4\n",
       4,
       {"pavement.groove_depth_mm", "only applies when surface = \"grooved\""}},
      {"MissingTireSection",
       "[operating]\nspeed_kmh = 70\n",
       1,
       {"required section [tire] missing"}},
      {"MissingTireFileKey",
       "[tire]\nwidth_mm = 180\n",
       1,
       {"key 'tire.file'", "required key missing"}},
      {"TireFileNotFound",
       "[tire]\nfile = \"nope.toml\"\n",
       2,
       {"key 'tire.file' = \"nope.toml\"", "file not found", "nope.toml"}},
      {"MalformedToml", kTire + "[operating]\nspeed_kmh = \n", 4, {"malformed TOML"}},
      {"DuplicateKey",
       kTire + "[operating]\nspeed_kmh = 50\nspeed_kmh = 70\n",
       5,
       {"malformed TOML"}},
      {"KeyOutsideAnySection",
       "speed_kmh = 70\n" + kTire,
       1,
       {"key 'speed_kmh'", "a key outside any section"}},
      {"PointMicrophoneWithoutCoordinates",
       kTire + "[[microphones]]\nposition = \"point\"\n",
       3,
       {"key 'microphones[0].x_mm'", "required key missing"}},
      {"CoordinatesOnCpxMicrophone",
       kTire + "[[microphones]]\nposition = \"cpx_rear\"\nz_mm = 100\n",
       5,
       {"microphones[0].z_mm", "only applies when position = \"point\""}},
      {"MicrophonesNotAnArray",
       kTire + "[microphones]\nposition = \"cpx_rear\"\n",
       3,
       {"key 'microphones'", "must be an array of tables", "[[microphones]]"}},
      {"DuplicateMicrophoneNames",
       kTire + "[[microphones]]\nname = \"m\"\n[[microphones]]\nname = \"m\"\nposition = "
               "\"cpx_front\"\n",
       5,
       {"microphones[1]", "two microphones share a name"}},
      {"EmptyBandRange",
       kTire + "[run]\nfmin_Hz = 2000\nfmax_Hz = 1000\n",
       5,
       {"run.fmax_Hz", "the band range is empty", "run.fmin_Hz < run.fmax_Hz"}},
      {"GroovesCloserThanWide",
       kTire + "[pavement]\nsurface = \"grooved\"\ngroove_width_mm = 10\ngroove_spacing_mm = 8\n",
       6,
       {"pavement.groove_spacing_mm", "= 8", "groove_spacing_mm > groove_width_mm"}},
      {"MeridionalRefinementWithAnOverride",
       kTire + "[mesh]\nmeridional_nodes = 31\nmeridional_refinement = 2\n",
       5,
       {"mesh.meridional_refinement", "= 2", "mesh.meridional_nodes = 31 is set",
        "one of mesh.meridional_nodes and mesh.meridional_refinement"}},
      {"WidthOutOfRange",
       "[tire]\nfile = \"tire.toml\"\nwidth_mm = 250\n",
       3,
       {"tire.width_mm", "= 250", "160 to 210 mm"}},
      {"BooleanAsString",
       kTire + "[output]\nfields = \"yes\"\n",
       4,
       {"output.fields", "\"yes\"", "wrong type", "true or false"}},
      {"MissingTextureFile",
       kTire + "[pavement]\nsurface = \"textured\"\ntexture_file = \"none.csv\"\n",
       5,
       {"pavement.texture_file", "file not found"}},
      {"PresetMisspelt",
       kTire + "[mesh]\npreset = \"fast\"\n",
       4,
       {"mesh.preset", "\"fast\"", "one of \"quick\", \"standard\", \"fine\""}},
  };
}

class BadCaseFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaseFile, EndsWithOneMessageNamingFileLineKeyValueAndAccepted) {
  const BadCase& bad = GetParam();
  CaseFolder folder("bad_" + bad.name);
  const auto path = folder.WriteFile("case.toml", bad.body);
  try {
    (void)LoadCase(path);
    FAIL() << "accepted a bad case file:\n" << bad.body;
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string where =
        bad.line > 0 ? path.string() + ":" + std::to_string(bad.line) + ":" : path.string();
    EXPECT_NE(message.find(where), std::string::npos)
        << "expected '" << where << "' in: " << message;
    for (const auto& fragment : bad.fragments)
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "expected '" << fragment << "' in: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(CaseFiles, BadCaseFile, ::testing::ValuesIn(BadCases()),
                         [](const auto& info) { return info.param.name; });

TEST(BadTireFile, ImpossibleModulusNamesTheTireFile) {
  CaseFolder folder("bad_tire_modulus");
  std::string tire = testing::kTireToml;
  tire.replace(tire.find("E_circumferential_MPa = 150"), 27, "E_circumferential_MPa = -150");
  folder.WriteFile("tire.toml", tire);
  try {
    (void)LoadCase(folder.WriteCase(""));
    FAIL() << "accepted a negative modulus";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("tire.toml:"), std::string::npos) << message;
    EXPECT_NE(message.find("materials.sidewall.E_circumferential_MPa' = -150"), std::string::npos)
        << message;
    EXPECT_NE(message.find("0.01 to 1e+06 MPa"), std::string::npos) << message;
  }
}

TEST(BadTireFile, MissingMaterialSection) {
  CaseFolder folder("bad_tire_section");
  std::string tire = testing::kTireToml;
  tire = tire.substr(0, tire.find("[materials.sidewall]"));
  folder.WriteFile("tire.toml", tire);
  try {
    (void)LoadCase(folder.WriteCase(""));
    FAIL() << "accepted a tire without sidewall material";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("required section [materials.sidewall] missing"),
              std::string::npos)
        << e.what();
  }
}

TEST(BadTireFile, RimLargerThanTire) {
  CaseFolder folder("bad_tire_rim");
  std::string tire = testing::kTireToml;
  tire.replace(tire.find("rim_diameter_mm = 381"), 21, "rim_diameter_mm = 700");
  folder.WriteFile("tire.toml", tire);
  try {
    (void)LoadCase(folder.WriteCase(""));
    FAIL() << "accepted a rim larger than the tire";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("geometry.outer_radius_mm"), std::string::npos) << message;
    EXPECT_NE(message.find("leaves no sidewall above the rim"), std::string::npos) << message;
  }
}

TEST(BadCaseFile, MissingCaseFile) {
  try {
    (void)LoadCase("/nonexistent/case.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/case.toml: file not found; accepted: a readable case file (TOML)");
  }
}

}  // namespace
}  // namespace tpn::core
