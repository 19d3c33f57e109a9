# Unit tests of tpn::studies: designs, study files, the runner (on an analytic analysis), the
# regressions and the report.
tpn_add_gtest(NAME unit_studies
  SOURCES
    analysis_test.cpp
    report_test.cpp
    study_test.cpp
  DEPS tpn::studies tpn::core fmt::fmt TBB::tbb nlohmann_json::nlohmann_json
  LABELS unit parallel)
