#pragma once

// Local contrast enhancement of a difference matrix (rows = reference frames,
// columns = observation frames), as in the paper's section "Task recognition
// using sequence based matching" and OpenSeqSLAM's doContrastEnhancement.m:
//
//   S_enh(i, j) = (S(i, j) − mean_W(i, j)) / std_W(i, j)
//
// over a window W around (i, j), with the N − 1 (sample) standard deviation as
// Matlab's std. The half width is h = window / 2 (integer division), so that
// window = 10 spans rows i − 5 … i + 5 (11 rows), exactly OpenSeqSLAM's
// a = max(1, i − R/2), b = min(m, i + R/2). Modes:
//  * kSquare (the paper; default): W = rows i − h … i + h × columns j − h … j +
//  h
//    ((2h + 1)² cells; the paper's "squared patches"). O(m·n) whatever the
//    window (running box sums in double over mean-centred values), O(m) extra
//    memory.
//  * kSquareCausal: the same rows, but only past columns j − 2h … j (the same
//    width 2h + 1), so that column j never depends on later observation frames
//    (for the on-line matcher).
//  * kReference1d (OpenSeqSLAM): W = rows i − h … i + h of column j only.
// Edges: windows are clipped to the matrix (fewer cells at the borders), as
// OpenSeqSLAM clips a and b.
// Guard: where std_W <= min_relative_std × std(S) (the whole matrix's std) or
// the window has a single cell, S_enh = 0 (OpenSeqSLAM would produce NaN or
// ±inf there; this is the one departure of kReference1d from it).
// Then, with `subtract_min` (default, as OpenSeqSLAM's DD = DD − min(DD)), the
// global minimum is subtracted so that every value is >= 0, which the SeqSLAM
// uniqueness ratio (best / second-best score) needs. NaN or infinite input
// throws std::invalid_argument.

#include <string>

#include "artis/util/enum_names.h"
#include "artis/util/types.h"

namespace artis::similarity {

enum class ContrastMode {
  kSquare,        ///< (2h+1) x (2h+1) window centred on (i, j) (the paper).
  kSquareCausal,  ///< Centred along the reference, past-only along the
                  ///< observation.
  kReference1d,   ///< 1-D window along the reference axis (OpenSeqSLAM).
};
/// The one name table of ContrastMode (util/enum_names.h).
inline constexpr util::EnumName<ContrastMode> kContrastModeNames[] = {
    {ContrastMode::kSquare, "square"},
    {ContrastMode::kSquareCausal, "square_causal"},
    {ContrastMode::kReference1d, "reference_1d"}};
constexpr util::EnumNameTable<ContrastMode> EnumNames(ContrastMode) {
  return kContrastModeNames;
}

/// Parses "square", "square_causal", "reference_1d"; throws
/// std::invalid_argument listing the valid names otherwise.
inline ContrastMode ContrastModeFromString(const std::string& name) {
  return util::EnumFromString<ContrastMode>(name, "contrast enhancement mode");
}
inline std::string ContrastModeToString(ContrastMode mode) {
  return util::EnumToString(mode);
}

struct ContrastEnhancementOptions {
  /// Window shape (the paper's square window by default).
  ContrastMode mode = ContrastMode::kSquare;
  /// Window size w; the half width is w / 2 (OpenSeqSLAM R = 10 → 11 cells).
  int window = 10;
  /// Guard: windows whose std is at most this fraction of the whole matrix's
  /// std give 0 instead of dividing by (almost) zero.
  double min_relative_std = 1e-6;
  /// Subtract the global minimum afterwards (OpenSeqSLAM), making S_enh >= 0.
  bool subtract_min = true;
  /// OpenMP threads; 0 uses OpenMP's default.
  int num_threads = 0;

  /// The one description of every field (util/options_visit.h).
  template <class V>
  static void Visit(V& v) {
    v.Field("mode",
            &ContrastEnhancementOptions::mode,
            "square window (paper), its causal variant, or OpenSeqSLAM's 1-D "
            "window");
    v.Field("window",
            &ContrastEnhancementOptions::window,
            "window size w (paper/OpenSeqSLAM: 10)");
    v.Field("min_relative_std",
            &ContrastEnhancementOptions::min_relative_std,
            "windows with std below this x the matrix std give 0");
    v.Field("subtract_min",
            &ContrastEnhancementOptions::subtract_min,
            "shift the result to be >= 0 (OpenSeqSLAM)");
    v.Field("num_threads",
            &ContrastEnhancementOptions::num_threads,
            "threads (0 = all)");
  }

  bool Check(std::string* why = nullptr) const;
};

/// Enhances `difference` (m x n) into `enhanced` (m x n; may not alias).
/// Throws std::invalid_argument for an empty matrix, NaN/inf, or bad options.
void EnhanceContrast(const MatrixXf& difference,
                     const ContrastEnhancementOptions& options,
                     MatrixXf* enhanced);

}  // namespace artis::similarity
