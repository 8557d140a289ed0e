// The OFF check of mesh_file_checks.h. CGAL 5.5's OFF scanner (CGAL/IO/OFF/File_scanner_OFF.h)
// reads each vertex and face line into a list of doubles with `>>`, stopping at the first
// token that is not one, and then trusts the list: it works out the colour entries as an
// unsigned difference (a short COFF line wraps it around and the colour is read past the
// end of the list), and casts a face's size and indices from double to size_t (undefined
// for negative or huge values). So the file is walked here line by line the way the scanner
// reads it, and handed on only when every line holds exactly what the scanner will take
// from it.
#include "mesh_files/mesh_file_checks.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace wtcheck {
namespace {

std::string num(std::uint64_t n) { return std::to_string(n); }

// The meaningful lines of an ASCII OFF file: '#' starts a comment, blank lines are skipped
// (as the scanner's skip_comment does).
class OffLines {
 public:
  explicit OffLines(std::istream& in) : in_(in) {}
  // The next line that is not blank once its comment is removed; false at the end.
  bool next(std::string& line) {
    while (std::getline(in_, line)) {
      ++number_;
      raw_ = line;
      if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      if (line.find_first_not_of(" \t\r\v\f") != std::string::npos) return true;
    }
    return false;
  }
  std::string where() const { return "line " + num(number_) + ": "; }
  // The last line next() returned, with its comment.
  const std::string& raw() const { return raw_; }

 private:
  std::istream& in_;
  std::uint64_t number_ = 0;
  std::string raw_;
};

// The line's numbers as the scanner reads them (`>>` into a double), or a message naming
// the first token that the scanner would stop at.
std::string numbers(const std::string& line, std::vector<double>& out) {
  out.clear();
  std::istringstream tokens(line);
  std::string token;
  while (tokens >> token) {
    std::istringstream one(token);
    double d = 0;
    if (!(one >> d) || one.peek() != std::char_traits<char>::eof() || !std::isfinite(d))
      return std::string("'").append(token.substr(0, 32)).append("' is not a finite number");
    out.push_back(d);
  }
  return "";
}

bool is_whole(double d) { return std::floor(d) == d; }

// A colour the scanner can convert: none, or 3 or 4 entries, either whole numbers in
// [0, 255] or fractions in [0, 1] (one entry, an index into a colour map, is refused).
std::string colour(const double* c, std::size_t n) {
  if (n == 0) return "";
  if (n != 3 && n != 4) return num(n) + " colour entries (expected none, 3 or 4)";
  const bool whole = is_whole(c[0]) && is_whole(c[1]) && is_whole(c[2]);
  for (std::size_t i = 0; i < 3; ++i)
    if (c[i] < 0 || c[i] > (whole ? 255.0 : 1.0))
      return whole ? "a colour entry outside [0, 255]" : "a colour entry outside [0, 1]";
  return "";
}

}  // namespace

std::string check_off_layout(const std::filesystem::path& path, std::uint64_t max_vertices, std::uint64_t max_faces) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open file";
  OffLines lines(in);
  std::string line;
  if (!lines.next(line)) return "empty file (expected an OFF header)";
  // The header: one keyword on a line of its own, then the three counts.
  std::istringstream head(line);
  std::string keyword, extra;
  head >> keyword >> extra;
  if (keyword != "OFF" && keyword != "COFF" && keyword != "NOFF" && keyword != "CNOFF")
    return lines.where() + "the header '" + line.substr(0, 32) +
           "' is not one this reader takes (OFF, COFF, NOFF or CNOFF, in ASCII, on a line of its own)";
  if (!extra.empty()) return lines.where() + "'" + extra.substr(0, 32) + "' after " + keyword + " (binary OFF is not read)";
  // CGAL's header reader takes the character after the keyword as the keyword's end and
  // then reads on: "OFF#12" would give it 12 vertices, so no comment on this line.
  if (lines.raw().find('#') != std::string::npos) return lines.where() + "a comment on the header line";
  const bool colours = keyword.find('C') != std::string::npos, normals = keyword.find('N') != std::string::npos;
  std::vector<double> v;
  if (!lines.next(line)) return "no vertex, face and edge counts after the header";
  // Three counts in digits only: CGAL reads them as int, its vertex count only when it
  // starts with a digit.
  std::istringstream counts(line);
  std::string token;
  std::size_t n_counts = 0;
  while (counts >> token)
    if (++n_counts > 3 || token.size() > 10 || token.find_first_not_of("0123456789") != std::string::npos ||
        std::stoull(token) > 2147483647u)
      return lines.where() + "expected three counts (vertices, faces, edges), each digits only and below 2^31";
  if (n_counts != 3) return lines.where() + "expected three counts (vertices, faces, edges), each digits only and below 2^31";
  numbers(line, v);
  if (v[1] > double(max_faces)) return "too many faces (the header claims " + num(std::uint64_t(v[1])) + ", at most " + num(max_faces) + ")";
  if (v[0] > double(max_vertices))
    return "too many vertices (the header claims " + num(std::uint64_t(v[0])) + ", at most " + num(max_vertices) + ")";
  const auto nv = std::uint64_t(v[0]), nf = std::uint64_t(v[1]);
  // The vertices: x y z, then the normal (NOFF), then the colour (COFF).
  const std::size_t coordinates = normals ? 6 : 3;
  for (std::uint64_t i = 0; i < nv; ++i) {
    if (!lines.next(line)) return "truncated: " + num(i) + " of the " + num(nv) + " vertices the header claims";
    if (std::string m = numbers(line, v); !m.empty()) return lines.where() + "vertex " + num(i) + ": " + m;
    if (v.size() < coordinates) return lines.where() + "vertex " + num(i) + ": " + num(v.size()) + " numbers, expected " + num(coordinates);
    if (!colours && v.size() != coordinates)
      return lines.where() + "vertex " + num(i) + ": " + num(v.size()) + " numbers, expected " + num(coordinates);
    if (std::string m = colour(v.data() + coordinates, v.size() - coordinates); !m.empty())
      return lines.where() + "vertex " + num(i) + ": " + m;
  }
  // The faces: a size of at least 3, that many indices of vertices, then a colour.
  for (std::uint64_t i = 0; i < nf; ++i) {
    if (!lines.next(line)) return "truncated: " + num(i) + " of the " + num(nf) + " faces the header claims";
    if (std::string m = numbers(line, v); !m.empty()) return lines.where() + "face " + num(i) + ": " + m;
    if (!is_whole(v[0]) || v[0] < 3 || v[0] > double(v.size() - 1))
      return lines.where() + "face " + num(i) + ": its size must be a whole number from 3 to the indices on its line";
    const auto n = std::size_t(v[0]);
    for (std::size_t j = 1; j <= n; ++j)
      if (!is_whole(v[j]) || v[j] < 0 || v[j] >= double(nv))
        return lines.where() + "face " + num(i) + ": index " + num(j - 1) + " is not a vertex (0 to " +
               (nv == 0 ? std::string("none") : num(nv - 1)) + ")";
    if (std::string m = colour(v.data() + n + 1, v.size() - n - 1); !m.empty()) return lines.where() + "face " + num(i) + ": " + m;
  }
  return "";
}

}  // namespace wtcheck
