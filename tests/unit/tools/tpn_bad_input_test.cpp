// Issue 9: every class of bad input in the README's table ("Bad input"), each through the command
// that reads it: exit status 2, one line naming the file (and line), the key and the value, what
// is accepted, and no output folder made. The README quotes these messages; a change to one
// fails here first.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace tpn::test {
namespace {

struct BadInput {
  std::string name;                                        // the README table's row
  std::vector<std::pair<std::string, std::string>> files;  // written into the scratch folder
  std::string args;                                        // `tpn ARGS`, run in the scratch folder
  std::vector<std::string> message;  // fragments of the one line on stderr, in order
};

// The quick case with one line replaced (exact match required).
std::string QuickCaseWith(const std::string& line, const std::string& replacement) {
  std::string text = ReadFile(Source("data/cases/quick_70kmh.toml"));
  const std::size_t at = text.find(line);
  EXPECT_NE(at, std::string::npos) << line;
  if (at != std::string::npos) text.replace(at, line.size(), replacement);
  const std::string tire = "\"../tires/piarc_smooth.toml\"";
  if (const std::size_t t = text.find(tire); t != std::string::npos)
    text.replace(t, tire.size(),
                 std::string("\"").append(Source("data/tires/piarc_smooth.toml")).append("\""));
  return text;
}

std::string TireWith(const std::string& line, const std::string& replacement) {
  std::string text = ReadFile(Source("data/tires/piarc_smooth.toml"));
  text.replace(text.find(line), line.size(), replacement);
  return text;
}

std::vector<BadInput> Table() {
  const std::string speed = "speed_kmh = 70.0";
  const std::string wav = ReadFile(Source("tests/data/quick_70kmh_cpx_rear.wav"));
  return {
      {"malformed TOML",
       {{"case.toml", QuickCaseWith(speed, "speed_kmh = 70.0.0")}},
       "check case.toml",
       {"case.toml:15: malformed TOML", "accepted: TOML 1.0"}},
      {"unknown key",
       {{"case.toml", QuickCaseWith(speed, "sped_kmh = 70.0")}},
       "check case.toml",
       {"case.toml:15: key 'operating.sped_kmh' = 70.0: unknown key in [operating]",
        "did you mean 'speed_kmh'?"}},
      {"wrong unit",
       {{"case.toml", QuickCaseWith(speed, "speed_kmh = \"70 mph\"")}},
       "check case.toml",
       {"case.toml:15: key 'operating.speed_kmh' = \"70 mph\": wrong type",
        "accepted: a number, 0 to 200 km/h"}},
      {"out-of-range value",
       {{"case.toml", QuickCaseWith(speed, "speed_kmh = 500.0")}},
       "check case.toml",
       {"case.toml:15: key 'operating.speed_kmh' = 500.0: out of range",
        "accepted: 0 to 200 km/h"}},
      {"impossible material",
       {{"tire.toml", TireWith("nu = 0.45", "nu = 1.2")},
        {"case.toml", "[tire]\nfile = \"tire.toml\"\n"}},
       "check case.toml",
       {"tire.toml:65: key 'materials.tread.nu' = 1.2: violates Eq 3.4",
        "accepted: |nu| < 1.05409"}},
      {"missing tire file",
       {{"case.toml",
         QuickCaseWith("file = \"../tires/piarc_smooth.toml\"", "file = \"nosuch.toml\"")}},
       "check case.toml",
       {"case.toml:11: key 'tire.file' = \"nosuch.toml\": file not found"}},
      {"a file name the system refuses",  // found by fuzzing: it was an internal error (exit 4)
       {{"case.toml", "[tire]\nfile = \"" + std::string(300, 'x') + ".toml\"\n"}},
       "check case.toml",
       {"case.toml:2: key 'tire.file' = \"xxx", ": File name too long (xxx"}},
      {"missing case file",
       {},
       "check nosuch.toml",
       {"nosuch.toml: file not found", "accepted: a readable case file (TOML)"}},
      {"mesh too coarse for the band",
       {},
       "air '" + Source("data/cases/quick_70kmh.toml") + "' --fmax-Hz 2500 --out out",
       {"key 'run.fmax_Hz' = 2500: the air mesh cannot carry this band",
        "accepted: run.fmax_Hz ≤ 1171 Hz with this target, or mesh.fluid_cells ≥ 214406"}},
      {"empty record",
       {{"r.csv", "time_s,pressure_Pa\n"}},
       "spectrum r.csv --out out",
       {"r.csv:1: key 'samples' = 0: only 0 samples after the header",
        "accepted: at least 2 samples"}},
      {"NaN in a record",
       {{"r.csv", "time_s,pressure_Pa\n0,1\n0.001,nan\n0.002,1\n"}},
       "spectrum r.csv --out out",
       {"r.csv:3: key 'pressure_Pa' = nan: not finite (NaN or Inf)"}},
      {"non-monotonic record",
       {{"r.csv", "time_s,pressure_Pa\n0,1\n0.002,1\n0.001,1\n"}},
       "spectrum r.csv --out out",
       {"r.csv:4: key 'time_s' = 0.001: time does not increase: 0.001 s here after 0.002 s on line "
        "3"}},
      {"truncated WAV",
       {{"r.wav", wav.substr(0, 3000)}},
       "spectrum r.wav --out out",
       {"r.wav: key 'data' = 2942 bytes: truncated file: the header declares 64496 bytes"}},
      {"missing record",
       {},
       "spectrum nosuch.csv --out out",
       {"nosuch.csv: cannot read (No such file or directory)"}},
      {"impossible footprint",
       {{"fp.csv", "load_N,length_mm,width_mm,area_mm2\n1980,110,75,9000\n"}},
       "calibrate stiffness --footprints fp.csv --out out",
       {"fp.csv:2: key 'area_mm2' = 9000: larger than length × width",
        "accepted: area ≤ length × width = 8250 mm²"}},
      {"unknown study design",
       {{"study.toml", "[study]\nname = \"s\"\nbase_case = \"" +
                           Source("data/cases/quick_70kmh.toml") +
                           "\"\nanalysis = \"footprint\"\n[[designs]]\ntype = \"fractional\"\n"}},
       "study study.toml --out out",
       {"study.toml:6: key 'designs[1].type' = \"fractional\": not a design",
        "accepted: full_factorial, one_at_a_time or latin_hypercube"}},
      {"bad option",
       {},
       "run '" + Source("data/cases/quick_70kmh.toml") + "' --threads -1 --out out",
       {"key '--threads' = -1: out of range", "accepted: 1 to 1024 (0 = all cores)"}},
  };
}

TEST(TpnBadInput, EveryClassEndsWithOneMessageAndExitTwoAndWritesNothing) {
  for (const BadInput& row : Table()) {
    SCOPED_TRACE(row.name);
    Scratch s("bad_input");
    for (const auto& [name, text] : row.files) s.Write(name, text);
    const CommandResult r = Tpn(row.args, s.dir());
    EXPECT_EQ(r.status, 2) << r.err;
    std::size_t at = 0;
    for (const std::string& fragment : row.message) {
      const std::size_t found = r.err.find(fragment, at);
      EXPECT_NE(found, std::string::npos) << "'" << fragment << "' in: " << r.err;
      if (found != std::string::npos) at = found + fragment.size();
    }
    EXPECT_EQ(r.err.find("tpn: error: "), r.err.rfind("tpn: error: ")) << "one message: " << r.err;
    EXPECT_FALSE(fs::exists(s.dir() / "out")) << "an output folder was made";
  }
}

TEST(TpnBadInput, AnUnwritableOutputFolderIsNamedAndNothingIsWritten) {
  Scratch s("bad_output");
  s.Write("afile", "a file where the output folder's parent should be");
  const CommandResult r = Tpn(
      "spectrum '" + Source("tests/fuzz/corpus/wav/pcm16_mono.wav") + "' --out afile/sub", s.dir());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("afile/sub: cannot create folder ('afile' is a file, not a folder)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(ReadFile(s.dir() / "afile"), "a file where the output folder's parent should be");
}

}  // namespace
}  // namespace tpn::test
