#include "mesh_files/mesh_file_checks.h"

#include <charconv>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace wtcheck {
namespace {

namespace fs = std::filesystem;

std::string num(std::uint64_t n) { return std::to_string(n); }

// A decimal count without sign or anything else; nullopt if it is not one (or overflows).
std::optional<std::uint64_t> plain_count(const std::string& s) {
  std::uint64_t v = 0;
  if (s.empty() || s[0] < '0' || s[0] > '9') return std::nullopt;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

// ---------------------------------------------------------------------------------------
// PLY, as CGAL 5.5's reader (CGAL/IO/PLY/PLY_reader.h) reads it.

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<PlyType> ply_type(const std::string& s) {
  if (s == "char" || s == "int8") return PlyType::i8;
  if (s == "uchar" || s == "uint8") return PlyType::u8;
  if (s == "short" || s == "int16") return PlyType::i16;
  if (s == "ushort" || s == "uint16") return PlyType::u16;
  if (s == "int" || s == "int32") return PlyType::i32;
  if (s == "uint" || s == "uint32") return PlyType::u32;
  if (s == "float" || s == "float32") return PlyType::f32;
  if (s == "double" || s == "float64") return PlyType::f64;
  return std::nullopt;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    case PlyType::f64: return 8;
  }
  return 1;
}

bool is_integer(PlyType t) { return t != PlyType::f32 && t != PlyType::f64; }
bool is_signed(PlyType t) { return t == PlyType::i8 || t == PlyType::i16 || t == PlyType::i32; }
// The largest non-negative value of an integer type.
std::uint64_t type_max(PlyType t) {
  switch (t) {
    case PlyType::i8: return 127;
    case PlyType::u8: return 255;
    case PlyType::i16: return 32767;
    case PlyType::u16: return 65535;
    case PlyType::i32: return 2147483647;
    default: return 4294967295u;
  }
}

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType type = PlyType::f32;   // the scalar's, or the list's entries
  PlyType count = PlyType::u8;   // the list's length
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  const PlyProperty* find(const std::string& n) const {
    for (const PlyProperty& p : properties)
      if (p.name == n) return &p;  // CGAL looks properties up by name, the first one
    return nullptr;
  }
};

// What CGAL's soup reader dereferences without checking: x, y, z as float or double
// (it casts them so), colours as uchar, a half-edge's source and target as uint.
std::string check_element_types(const PlyElement& e) {
  const auto scalar_of = [&](const char* n, std::initializer_list<PlyType> ok, const char* what) -> std::string {
    const PlyProperty* p = e.find(n);
    if (!p) return "";
    bool good = !p->list;
    if (good) {
      good = false;
      for (PlyType t : ok) good = good || p->type == t;
    }
    return good ? "" : "element " + e.name + ": property " + n + " must be " + what;
  };
  const bool vertex = e.name == "vertex" || e.name == "vertices";
  const bool face = e.name == "face" || e.name == "faces";
  if (vertex)
    for (const char* n : {"x", "y", "z"}) {
      if (!e.find(n)) return "element " + e.name + " has no property " + n;
      if (std::string m = scalar_of(n, {PlyType::f32, PlyType::f64}, "float or double"); !m.empty()) return m;
    }
  if (vertex || face)
    for (const char* n : {"red", "green", "blue", "r", "g", "b"})
      if (std::string m = scalar_of(n, {PlyType::u8}, "uchar"); !m.empty()) return m;
  if (e.name == "halfedge")
    for (const char* n : {"source", "target"})
      if (std::string m = scalar_of(n, {PlyType::u32}, "uint"); !m.empty()) return m;
  if (e.count > 0 && e.properties.empty()) return "element " + e.name + " claims " + num(e.count) + " items but has no properties";
  return "";
}

// Whitespace-separated tokens, as `stream >> value` reads them.
class Tokens {
 public:
  explicit Tokens(std::istream& in) : in_(in) {}
  bool next(std::string& t) {
    t.clear();
    int c;
    while ((c = in_.get()) != EOF && is_space(c)) {
    }
    if (c == EOF) return false;
    do t.push_back(char(c));
    while ((c = in_.get()) != EOF && !is_space(c));
    return true;
  }

 private:
  static bool is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  std::istream& in_;
};

// The whole token is one number of the type, in plain decimal: then CGAL's reader (stream
// extraction for integers, CGAL::IO::iformat for floats) consumes exactly this token, and
// the walk and the reader stay aligned.
bool whole_number(const std::string& t, PlyType type) {
  std::size_t i = (t.size() > 1 && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
    return i - from;
  };
  if (is_integer(type)) return digits() > 0 && i == t.size();
  std::size_t mantissa = digits();
  if (i < t.size() && t[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '-' || t[i] == '+')) ++i;
    if (digits() == 0) return false;
  }
  return i == t.size();
}

std::string item_name(const PlyElement& e, std::uint64_t i, const PlyProperty& p) {
  return "element " + e.name + " item " + num(i) + ", property " + p.name;
}

std::string walk_ascii(std::istream& in, std::uint64_t body_bytes, const std::vector<PlyElement>& elements) {
  Tokens tokens(in);
  std::string t;
  // A list of N entries takes at least 2N - 1 more bytes: N tokens and the spaces between.
  for (const PlyElement& e : elements)
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const PlyProperty& p : e.properties) {
        if (!tokens.next(t)) return "truncated: " + item_name(e, i, p) + " is missing (" + num(e.count) + " items claimed)";
        if (!p.list) {
          if (!whole_number(t, p.type)) return item_name(e, i, p) + ": '" + t.substr(0, 24) + "' is not a decimal number";
          continue;
        }
        const auto n = plain_count(t);
        if (!n || *n > type_max(p.count))
          return item_name(e, i, p) + ": list length '" + t.substr(0, 24) + "' is not a count that fits its type";
        if (*n > body_bytes / 2 + 1)
          return item_name(e, i, p) + ": a list of " + num(*n) + " entries, more than the file holds";
        for (std::uint64_t k = 0; k < *n; ++k) {
          if (!tokens.next(t)) return "truncated: " + item_name(e, i, p) + " has fewer than its " + num(*n) + " entries";
          if (!whole_number(t, p.type)) return item_name(e, i, p) + ": '" + t.substr(0, 24) + "' is not a decimal number";
        }
      }
  return "";
}

std::string walk_binary(std::istream& in, std::uint64_t body_bytes, const std::vector<PlyElement>& elements, bool big_endian) {
  std::uint64_t left = body_bytes;
  const auto truncated = [&](const PlyElement& e, std::uint64_t i) {
    return "truncated: element " + e.name + " ends at item " + num(i) + " of the " + num(e.count) + " claimed";
  };
  for (const PlyElement& e : elements) {
    bool fixed = true;
    std::uint64_t bytes = 0;
    for (const PlyProperty& p : e.properties) {
      fixed = fixed && !p.list;
      bytes += type_size(p.type);
    }
    if (e.count == 0) continue;
    if (fixed) {  // every item the same size: one check, one skip
      if (e.count > left / bytes) return truncated(e, left / bytes);
      left -= e.count * bytes;
      in.ignore(std::streamsize(e.count * bytes));
      continue;
    }
    for (std::uint64_t i = 0; i < e.count; ++i)
      for (const PlyProperty& p : e.properties) {
        if (!p.list) {
          if (left < type_size(p.type)) return truncated(e, i);
          left -= type_size(p.type);
          in.ignore(std::streamsize(type_size(p.type)));
          continue;
        }
        const std::size_t cs = type_size(p.count);
        unsigned char b[4] = {0, 0, 0, 0};
        if (left < cs || !in.read(reinterpret_cast<char*>(b), std::streamsize(cs))) return truncated(e, i);
        left -= cs;
        std::uint64_t n = 0;
        for (std::size_t k = 0; k < cs; ++k) n |= std::uint64_t(b[big_endian ? cs - 1 - k : k]) << (8 * k);
        if (is_signed(p.count) && (n >> (8 * cs - 1)) != 0)
          return item_name(e, i, p) + ": a list of negative length";
        if (n > left / type_size(p.type))
          return item_name(e, i, p) + ": a list of " + num(n) + " entries, more than the rest of the file holds";
        left -= n * type_size(p.type);
        in.ignore(std::streamsize(n * type_size(p.type)));
      }
  }
  return "";
}

}  // namespace

std::string check_obj_counts(const fs::path& path, std::uint64_t max_vertices, std::uint64_t max_faces) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open file";
  std::uint64_t vertices = 0, faces = 0;
  std::string line;
  while (std::getline(in, line)) {
    std::size_t k = line.find_first_not_of(" \t\r");
    if (k == std::string::npos || k + 1 >= line.size() || (line[k + 1] != ' ' && line[k + 1] != '\t')) continue;
    if (line[k] == 'v' && ++vertices > max_vertices) return "too many vertices (more than " + num(max_vertices) + ")";
    if (line[k] == 'f' && ++faces > max_faces) return "too many faces (more than " + num(max_faces) + ")";
  }
  return "";
}

std::string check_ply_layout(const fs::path& path, std::uint64_t max_vertices, std::uint64_t max_faces) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open file";
  std::error_code ec;
  const std::uint64_t size = fs::file_size(path, ec);
  if (ec) return "cannot read file";
  enum class Format { ascii, little, big } format = Format::ascii;
  std::vector<PlyElement> elements;
  std::string line;
  bool ended = false;
  std::uint64_t header_bytes = 0;
  for (std::uint64_t n = 1; !ended && std::getline(in, line); ++n) {
    header_bytes += line.size() + 1;
    if (header_bytes > (1u << 20)) return "the header is longer than 1 MiB";
    std::istringstream iss(line);
    const std::string where = "header line " + num(n) + ": ";
    if (n == 1) {
      std::string signature;
      if (!(iss >> signature) || signature != "ply") return "not a PLY file (the first line is not \"ply\")";
      continue;
    }
    if (n == 2) {
      std::string tag, name, version;
      if (!(iss >> tag >> name >> version)) return where + "expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"";
      if (name == "ascii") format = Format::ascii;
      else if (name == "binary_little_endian") format = Format::little;
      else if (name == "binary_big_endian") format = Format::big;
      else return where + "unknown format '" + name.substr(0, 40) + "'";
      continue;
    }
    std::string keyword;
    if (!(iss >> keyword)) return where + "empty";
    if (keyword == "element") {
      std::string name, count;
      iss >> name >> count;
      const auto c = plain_count(count);
      if (name.empty() || !c) return where + "expected \"element NAME COUNT\"";
      elements.push_back({name, *c, {}});
    } else if (keyword == "property") {
      if (elements.empty()) return where + "a property before any element";
      std::string type, a, b;
      if (!(iss >> type >> a)) return where + "expected \"property TYPE NAME\"";
      if (type == "list") {
        if (!(iss >> b)) return where + "expected \"property list COUNT_TYPE TYPE NAME\"";
        const auto count = ply_type(a), entry = ply_type(b);
        std::string name;
        iss >> name;
        // CGAL skips what it cannot type; so does the walk (the layout is CGAL's).
        if (count && is_integer(*count) && entry && !name.empty()) elements.back().properties.push_back({name, true, *entry, *count});
      } else if (const auto t = ply_type(type)) {
        elements.back().properties.push_back({a, false, *t, PlyType::u8});
      }
    } else if (keyword == "end_header") {
      ended = true;
    }
  }
  if (!ended) return "the header has no end_header line";
  for (const PlyElement& e : elements) {
    if (std::string m = check_element_types(e); !m.empty()) return m;
    if ((e.name == "face" || e.name == "faces") && e.count > max_faces)
      return "too many faces (element " + e.name + " claims " + num(e.count) + ", at most " + num(max_faces) + ")";
    if ((e.name == "vertex" || e.name == "vertices") && e.count > max_vertices)
      return "too many vertices (element " + e.name + " claims " + num(e.count) + ", at most " + num(max_vertices) + ")";
  }
  const std::uint64_t body = std::uint64_t(in.tellg());
  const std::uint64_t body_bytes = size > body ? size - body : 0;
  return format == Format::ascii ? walk_ascii(in, body_bytes, elements)
                                 : walk_binary(in, body_bytes, elements, format == Format::big);
}

}  // namespace wtcheck
