#pragma once
// GTSPLIB files (TSPLIB 95 plus GTSP_SETS / GTSP_SET_SECTION), as in the GLKH and GLNS
// distributions. Distances follow TSPLIB 95 exactly: EUC_2D (nint), CEIL_2D, ATT
// (pseudo-Euclidean, rounded up), GEO (PI = 3.141592, RRR = 6378.388), MAN_2D, MAX_2D; EXPLICIT
// with FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, LOWER_DIAG_ROW and their _COL forms.
// Extension: an EDGE_WEIGHT_SECTION entry "inf" is a forbidden edge. Malformed input throws
// ParseError naming file, line, column and the problem.

#include <string>
#include <vector>

#include "gtsp/instance.hpp"
#include "gtsp/parse_error.hpp"

namespace bi::gtsp {

// Largest DIMENSION accepted: the dense matrix of 5000 nodes is 200 MB.
inline constexpr int kMaxGtsplibNodes = 5000;

Instance readGtsplib(const std::string& path);
// `file_name` is used in error messages only.
Instance parseGtsplib(const std::string& text, const std::string& file_name);

// How writeGtsplib writes a forbidden edge: as a finite penalty (forbiddenPenalty) that GLNS
// and glns-cpp read, or as this reader's "inf" extension, which reads back as forbidden.
enum class ForbiddenAs { kPenalty, kInfinity };

// The GLNS `.gtsp` form: TYPE AGTSP (GTSP if symmetric), EDGE_WEIGHT_TYPE EXPLICIT,
// FULL_MATRIX, GTSP_SET_SECTION. Non-integer costs are written with 17 significant digits.
std::string writeGtsplib(const Instance& instance, ForbiddenAs forbidden = ForbiddenAs::kPenalty);
void writeGtsplibFile(const Instance& instance, const std::string& path,
                      ForbiddenAs forbidden = ForbiddenAs::kPenalty);
// A cost larger than any tour made of allowed edges, safe in 64-bit integers.
double forbiddenPenalty(const Instance& instance);

// TSPLIB TOUR file (TOUR_SECTION, 1-based ids ending with -1): 0-based node ids in order.
std::vector<int> readTourFile(const std::string& path);
std::vector<int> parseTour(const std::string& text, const std::string& file_name);

}  // namespace bi::gtsp
