// CalculiX .dat reader (ccx_dat.hpp). Header lines name the quantity, the set and the total time;
// the rows below hold integers and Fortran-formatted reals, where a three-digit exponent loses its
// 'E' ("1.234567-100"), which is repaired before conversion. Lines with words and no "for set"
// (step banners) are skipped.
#include "tbc/fem/ccx_dat.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tbc/core/errors.hpp"

namespace tbc::fem {
namespace {

/// A Fortran real as a double; false if `s` is not a number.
bool to_double(std::string s, double& out) {
  // "1.234567-100" -> "1.234567E-100"
  const auto pos = s.find_first_of("+-", 1);
  if (pos != std::string::npos && s.find_first_of("eEdD") == std::string::npos && std::isdigit(static_cast<unsigned char>(s[pos - 1])))
    s.insert(s.begin() + std::ptrdiff_t(pos), 'E');
  for (char& c : s)
    if (c == 'd' || c == 'D') c = 'E';
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && end != s.c_str();
}

std::string quantity_of(const std::string& head) {
  if (head.rfind("stresses", 0) == 0) return "S";
  if (head.rfind("global coordinates", 0) == 0) return "COORD";
  if (head.rfind("displacements", 0) == 0) return "U";
  if (head.rfind("strains", 0) == 0) return "E";
  return head.substr(0, head.find(' '));
}

}  // namespace

// ---
std::vector<const DatBlock*> CcxDat::find(const std::string& quantity, const std::string& set) const {
  std::vector<const DatBlock*> out;
  for (const auto& b : blocks)
    if (b.quantity == quantity && b.set == set) out.push_back(&b);
  return out;
}

// ---
CcxDat parse_ccx_dat(std::string_view text, const std::string& source) {
  CcxDat dat;
  dat.source = source;
  std::istringstream in{std::string(text)};
  std::string line;
  int lineno = 0;
  DatBlock* cur = nullptr;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const std::string body = line.substr(first);
    const auto for_set = body.find(" for set ");
    if (for_set != std::string::npos) {
      const auto and_time = body.find(" and time ", for_set);
      if (and_time == std::string::npos)
        throw InputError(source + ":" + std::to_string(lineno) + ": header without ' and time ': " + body);
      DatBlock b;
      b.quantity = quantity_of(body);
      b.set = body.substr(for_set + 9, and_time - for_set - 9);
      std::string t = body.substr(and_time + 10);
      t.erase(0, t.find_first_not_of(' '));
      t.erase(t.find_last_not_of(' ') + 1);
      if (!to_double(t, b.time))
        throw InputError(source + ":" + std::to_string(lineno) + ": cannot read the time '" + t + "'");
      dat.blocks.push_back(std::move(b));
      cur = &dat.blocks.back();
      continue;
    }
    std::istringstream ws(body);
    std::vector<double> row;
    std::string tok;
    bool numeric = true;
    while (ws >> tok) {
      double v;
      if (!to_double(tok, v)) {
        numeric = false;
        break;
      }
      row.push_back(v);
    }
    if (!numeric) {
      // A banner ("S T E P 1", "INCREMENT 3") ends the current block; anything else with a
      // leading digit is a broken row.
      if (std::isdigit(static_cast<unsigned char>(body[0])) || body[0] == '-')
        throw InputError(source + ":" + std::to_string(lineno) + ": malformed row: " + body);
      cur = nullptr;
      continue;
    }
    if (!cur) throw InputError(source + ":" + std::to_string(lineno) + ": numbers outside any block: " + body);
    cur->rows.push_back(std::move(row));
  }
  return dat;
}

// ---
CcxDat read_ccx_dat(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open the CalculiX .dat file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_ccx_dat(ss.str(), path);
}

}  // namespace tbc::fem
