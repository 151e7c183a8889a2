// Reading CalculiX's .dat output (the tables of *EL PRINT and *NODE PRINT).
// A .dat is a sequence of blocks, each a header line such as
//   " stresses (elem, integ.pnt.,sxx,syy,szz,sxy,sxz,syz) for set PROBE_P1 and time  0.3000000E+03"
// followed by rows of numbers, in the deck's units (kDeckLengthUnit, kDeckStressUnit below; times
// in s, the total time of the analysis). The parser keeps them as printed; probe_histories converts.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace tbc::fem {

/// The deck's unit system: micrometre, micronewton, MPa, second (consistent: 1 uN/um^2 = 1 MPa).
/// Not SI because CalculiX refuses elements whose Jacobian determinant is below an absolute
/// threshold (about 1e-20): thin plane-stress slabs of micrometre elements in metres fail.
/// alpha stays 1/K; Norton A is in s^-1 MPa^-n. Coordinates and stresses are converted on writing and
/// on reading back (probe_histories).
inline constexpr double kDeckLengthUnit = 1e-6;  ///< metres per deck length unit
inline constexpr double kDeckStressUnit = 1e6;   ///< pascals per deck stress unit


/// One block of a .dat file.
struct DatBlock {
  std::string quantity;  ///< "S" (stresses), "COORD" (integration-point coordinates), "U" (displacements), or the header's first word
  std::string set;       ///< the set name, upper case as CalculiX prints it
  double time = 0;       ///< total time [s]
  /// Rows: for element quantities {element, integration point, values...}; for nodal ones
  /// {node, values...}; as doubles.
  std::vector<std::vector<double>> rows;
};

/// All blocks of a .dat file.
struct CcxDat {
  std::string source;
  std::vector<DatBlock> blocks;
  /// The blocks of a quantity and set, in file order (time order).
  std::vector<const DatBlock*> find(const std::string& quantity, const std::string& set) const;
};

/// Parses .dat text; `source` names it in messages. Throws InputError on a malformed line
/// (file:line and the line's text).
CcxDat parse_ccx_dat(std::string_view text, const std::string& source);

/// Reads and parses a .dat file (IoError if it cannot be read).
CcxDat read_ccx_dat(const std::string& path);

}  // namespace tbc::fem
