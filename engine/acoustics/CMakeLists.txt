# tpn::acoustics — spectra (Eq 4.4–4.6, Welch), one-third-octave bands (IEC 61260-1), frequency
# weightings (IEC 61672-1), levels (Eq 4.23, Eq 6.1, Eq 2.2), known tones separated from the
# broadband (ISO 1996-2 Annex J), the record → band-table analysis,
# and the probes of a run: microphone placement, resampled recording, SPL maps (CSV, SVG via io).
tpn_add_module(NAME acoustics
  SOURCES
    analysis.cpp
    bands.cpp
    levels.cpp
    microphones.cpp
    option_checks.cpp
    probes.cpp
    recorder_archive.cpp
    spectrum.cpp
    spl_map.cpp
    tones.cpp
    weighting.cpp
  DEPS tpn::core Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt tpn::io)
