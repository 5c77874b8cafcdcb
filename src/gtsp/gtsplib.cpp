#include "gtsp/gtsplib.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "gtsp/tsplib_distance.hpp"

namespace bi::gtsp {
namespace {

struct Token {
  std::string text;
  int line = 0;
  int column = 0;
};

// Walks the text keeping line and column for error messages.
class Cursor {
 public:
  Cursor(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw ParseError(file_, line, column, message);
  }
  [[noreturn]] void failHere(const std::string& message) const { fail(line_, column(), message); }

  int line() const { return line_; }
  int column() const { return static_cast<int>(i_ - line_start_) + 1; }
  bool atEnd() const { return i_ >= s_.size(); }

  void skipBlanks() {  // spaces on this line only
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  void skipWhitespace() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++i_;
        ++line_;
        line_start_ = i_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++i_;
      } else {
        break;
      }
    }
  }
  // The next whitespace-separated token, possibly on a later line; nullopt at end of text.
  std::optional<Token> next() {
    skipWhitespace();
    if (atEnd()) return std::nullopt;
    Token token{{}, line_, column()};
    const std::size_t begin = i_;
    while (i_ < s_.size() && !isSpace(s_[i_])) ++i_;
    token.text = s_.substr(begin, i_ - begin);
    return token;
  }
  // A header key: letters, digits, '_' up to ':' or a blank.
  Token key() {
    skipWhitespace();
    Token token{{}, line_, column()};
    const std::size_t begin = i_;
    while (i_ < s_.size() && s_[i_] != ':' && !isSpace(s_[i_])) ++i_;
    token.text = s_.substr(begin, i_ - begin);
    return token;
  }
  bool consume(char c) {
    skipBlanks();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  // The rest of the current line, trimmed; leaves the cursor at the line break.
  std::string restOfLine() {
    skipBlanks();
    const std::size_t begin = i_;
    while (i_ < s_.size() && s_[i_] != '\n') ++i_;
    std::size_t end = i_;
    while (end > begin && isSpace(s_[end - 1])) --end;
    return s_.substr(begin, end - begin);
  }

 private:
  static bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }
  const std::string& s_;
  const std::string& file_;
  std::size_t i_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;
};

// `what` is a callable giving the field's description, built only when there is an error (the
// matrices have up to millions of tokens).
template <typename What>
double toNumber(const Cursor& cursor, const Token& token, const What& what) {
  const char* begin = token.text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(value))
    cursor.fail(token.line, token.column,
                "expected a number for " + std::string(what()) + ", got '" + token.text + "'");
  return value;
}

template <typename What>
long toInteger(const Cursor& cursor, const Token& token, const What& what) {
  const double value = toNumber(cursor, token, what);
  if (value != std::floor(value) || std::fabs(value) > 1e15)
    cursor.fail(token.line, token.column,
                "expected an integer for " + std::string(what()) + ", got '" + token.text + "'");
  return static_cast<long>(value);
}

template <typename What>
Token need(Cursor& cursor, const What& what) {
  auto token = cursor.next();
  if (!token) cursor.failHere("unexpected end of file in " + std::string(what()));
  return *token;
}

bool isSection(const std::string& key) {
  return key.size() > 8 && key.compare(key.size() - 8, 8, "_SECTION") == 0;
}

struct Header {
  std::string name;
  std::string type;
  std::optional<long> dimension;
  std::optional<long> sets;
  std::string edge_weight_type;
  std::string edge_weight_format;
  Token dimension_at, sets_at, type_at, ewt_at, ewf_at;
};

struct Parsed {
  Header header;
  std::vector<double> x, y;
  std::vector<char> has_coord;
  bool coords = false;
  std::vector<double> matrix;  // n*n when explicit
  bool explicit_weights = false;
  std::vector<int> cluster_of_node;
  bool sets = false;
  int sets_line = 0;
};

int requireDimension(Cursor& cursor, const Parsed& p, const Token& at) {
  if (!p.header.dimension)
    cursor.fail(at.line, at.column, at.text + " before DIMENSION");
  return static_cast<int>(*p.header.dimension);
}

void parseCoords(Cursor& cursor, Parsed& p, const Token& at, bool keep) {
  const int n = requireDimension(cursor, p, at);
  if (keep) {
    p.x.assign(static_cast<std::size_t>(n), 0.0);
    p.y.assign(static_cast<std::size_t>(n), 0.0);
    p.has_coord.assign(static_cast<std::size_t>(n), 0);
    p.coords = true;
  }
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) {
    auto what = [&] {
      return at.text + " (entry " + std::to_string(k + 1) + " of " + std::to_string(n) + ")";
    };
    const Token id_token = need(cursor, what);
    const long id = toInteger(cursor, id_token, [&] { return at.text + " node id"; });
    if (id < 1 || id > n)
      cursor.fail(id_token.line, id_token.column,
                  "node id " + id_token.text + " outside 1.." + std::to_string(n));
    if (seen[static_cast<std::size_t>(id - 1)])
      cursor.fail(id_token.line, id_token.column, "node " + id_token.text + " listed twice in " + at.text);
    seen[static_cast<std::size_t>(id - 1)] = 1;
    const double xv = toNumber(cursor, need(cursor, what), [&] { return "x of node " + id_token.text; });
    const double yv = toNumber(cursor, need(cursor, what), [&] { return "y of node " + id_token.text; });
    if (keep) {
      p.x[static_cast<std::size_t>(id - 1)] = xv;
      p.y[static_cast<std::size_t>(id - 1)] = yv;
      p.has_coord[static_cast<std::size_t>(id - 1)] = 1;
    }
  }
}

void parseWeights(Cursor& cursor, Parsed& p, const Token& at) {
  const int n = requireDimension(cursor, p, at);
  std::string format = p.header.edge_weight_format;
  if (format.empty()) format = "FULL_MATRIX";
  // The column forms of a symmetric matrix are the row forms of its transpose.
  if (format == "UPPER_COL") format = "LOWER_ROW";
  else if (format == "LOWER_COL") format = "UPPER_ROW";
  else if (format == "UPPER_DIAG_COL") format = "LOWER_DIAG_ROW";
  else if (format == "LOWER_DIAG_COL") format = "UPPER_DIAG_ROW";
  const std::size_t nn = static_cast<std::size_t>(n);
  p.matrix.assign(nn * nn, 0.0);
  p.explicit_weights = true;
  auto read = [&](int i, int j) {
    const Token token = need(cursor, [&] {
      return "EDGE_WEIGHT_SECTION (" + format + ", row " + std::to_string(i + 1) + ", column " +
             std::to_string(j + 1) + ")";
    });
    // Extension (not TSPLIB): "inf" marks a forbidden edge.
    if (token.text == "inf" || token.text == "INF") return kForbidden;
    return toNumber(cursor, token, [] { return "EDGE_WEIGHT_SECTION"; });
  };
  auto put = [&](int i, int j, double v, bool mirror) {
    p.matrix[static_cast<std::size_t>(i) * nn + static_cast<std::size_t>(j)] = v;
    if (mirror) p.matrix[static_cast<std::size_t>(j) * nn + static_cast<std::size_t>(i)] = v;
  };
  if (format == "FULL_MATRIX") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) put(i, j, read(i, j), false);
  } else if (format == "UPPER_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) put(i, j, read(i, j), true);
  } else if (format == "LOWER_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) put(i, j, read(i, j), true);
  } else if (format == "UPPER_DIAG_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = i; j < n; ++j) put(i, j, read(i, j), true);
  } else if (format == "LOWER_DIAG_ROW") {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j <= i; ++j) put(i, j, read(i, j), true);
  } else {
    const Token& f = p.header.ewf_at;
    cursor.fail(f.line, f.column, "unsupported EDGE_WEIGHT_FORMAT '" + format + "'");
  }
}

void parseSets(Cursor& cursor, Parsed& p, const Token& at) {
  const int n = requireDimension(cursor, p, at);
  if (!p.header.sets) cursor.fail(at.line, at.column, "GTSP_SET_SECTION before GTSP_SETS");
  const int m = static_cast<int>(*p.header.sets);
  if (m > n)
    cursor.fail(p.header.sets_at.line, p.header.sets_at.column,
                "GTSP_SETS " + std::to_string(m) + " exceeds DIMENSION " + std::to_string(n));
  p.cluster_of_node.assign(static_cast<std::size_t>(n), -1);
  p.sets = true;
  p.sets_line = at.line;
  std::vector<char> seen_set(static_cast<std::size_t>(m), 0);
  for (int k = 0; k < m; ++k) {
    auto what = [&] {
      return "GTSP_SET_SECTION (set " + std::to_string(k + 1) + " of " + std::to_string(m) + ")";
    };
    const Token id_token = need(cursor, what);
    const long id = toInteger(cursor, id_token, [] { return "GTSP set id"; });
    if (id < 1 || id > m)
      cursor.fail(id_token.line, id_token.column,
                  "GTSP set id " + id_token.text + " outside 1.." + std::to_string(m));
    if (seen_set[static_cast<std::size_t>(id - 1)])
      cursor.fail(id_token.line, id_token.column, "GTSP set " + id_token.text + " listed twice");
    seen_set[static_cast<std::size_t>(id - 1)] = 1;
    int members = 0;
    for (;;) {
      const Token token = need(cursor, what);
      const long v = toInteger(cursor, token, [&] { return "node id in GTSP set " + id_token.text; });
      if (v == -1) break;
      if (v < 1 || v > n)
        cursor.fail(token.line, token.column,
                    "node id " + token.text + " outside 1.." + std::to_string(n));
      int& slot = p.cluster_of_node[static_cast<std::size_t>(v - 1)];
      if (slot >= 0)
        cursor.fail(token.line, token.column,
                    "node " + token.text + " is in GTSP sets " + std::to_string(slot + 1) +
                        " and " + id_token.text);
      slot = static_cast<int>(id - 1);
      ++members;
    }
    if (members == 0)
      cursor.fail(id_token.line, id_token.column, "GTSP set " + id_token.text + " is empty");
  }
}

void skipUntilMinusOne(Cursor& cursor, const Token& at) {
  for (;;) {
    const Token token = need(cursor, [&] { return at.text; });
    if (token.text == "-1" || token.text == "EOF") return;
  }
}

long positiveHeaderInteger(Cursor& cursor, const Token& key, const std::string& value,
                           long max_value) {
  Token token{value, key.line, key.column};
  if (value.empty()) cursor.fail(key.line, key.column, key.text + " has no value");
  const long v = toInteger(cursor, token, [&] { return key.text; });
  if (v < 1) cursor.fail(key.line, key.column, key.text + " must be positive, got " + value);
  if (v > max_value)
    cursor.fail(key.line, key.column,
                key.text + " " + value + " exceeds the limit of " + std::to_string(max_value));
  return v;
}

}  // namespace

Instance parseGtsplib(const std::string& text, const std::string& file_name) {
  Cursor cursor(text, file_name);
  Parsed p;
  Header& h = p.header;
  for (;;) {
    cursor.skipWhitespace();
    if (cursor.atEnd()) break;
    const Token key = cursor.key();
    if (key.text.empty()) cursor.failHere("expected a KEY : value line or a section");
    if (key.text == "EOF") break;
    if (isSection(key.text)) {
      cursor.consume(':');
      if (key.text == "NODE_COORD_SECTION") parseCoords(cursor, p, key, true);
      else if (key.text == "DISPLAY_DATA_SECTION") parseCoords(cursor, p, key, false);
      else if (key.text == "EDGE_WEIGHT_SECTION") parseWeights(cursor, p, key);
      else if (key.text == "GTSP_SET_SECTION") parseSets(cursor, p, key);
      else if (key.text == "FIXED_EDGES_SECTION") skipUntilMinusOne(cursor, key);
      else cursor.fail(key.line, key.column, "unsupported section " + key.text);
      continue;
    }
    if (!cursor.consume(':'))
      cursor.fail(key.line, key.column, "expected ':' after " + key.text);
    const std::string value = cursor.restOfLine();
    if (key.text == "NAME") h.name = value;
    else if (key.text == "COMMENT" || key.text == "DISPLAY_DATA_TYPE" ||
             key.text == "NODE_COORD_TYPE" || key.text == "CAPACITY") {
    } else if (key.text == "TYPE") {
      h.type = value;
      h.type_at = key;
    } else if (key.text == "DIMENSION") {
      h.dimension = positiveHeaderInteger(cursor, key, value, kMaxGtsplibNodes);
      h.dimension_at = key;
    } else if (key.text == "GTSP_SETS") {
      h.sets = positiveHeaderInteger(cursor, key, value, kMaxGtsplibNodes);
      h.sets_at = key;
    } else if (key.text == "EDGE_WEIGHT_TYPE") {
      h.edge_weight_type = value;
      h.ewt_at = key;
    } else if (key.text == "EDGE_WEIGHT_FORMAT") {
      h.edge_weight_format = value;
      h.ewf_at = key;
    } else {
      cursor.fail(key.line, key.column, "unknown header key " + key.text);
    }
  }

  // TYPE may carry a remark after the word ("GTSP (M.~Hofmeister)").
  const std::string type_word = h.type.substr(0, h.type.find_first_of(" \t("));
  if (h.type.empty()) cursor.fail(cursor.line(), 0, "missing TYPE");
  const bool plain_tsp = type_word == "TSP" || type_word == "ATSP";
  if (type_word != "GTSP" && type_word != "AGTSP" && !plain_tsp)
    cursor.fail(h.type_at.line, h.type_at.column,
                "TYPE must be GTSP or AGTSP (or TSP/ATSP), got '" + h.type + "'");
  if (!h.dimension) cursor.fail(cursor.line(), 0, "missing DIMENSION");
  const int n = static_cast<int>(*h.dimension);
  if (h.edge_weight_type.empty()) cursor.fail(cursor.line(), 0, "missing EDGE_WEIGHT_TYPE");

  std::vector<double> costs;
  const std::size_t nn = static_cast<std::size_t>(n);
  if (h.edge_weight_type == "EXPLICIT") {
    if (!p.explicit_weights) cursor.fail(cursor.line(), 0, "EDGE_WEIGHT_TYPE EXPLICIT but no EDGE_WEIGHT_SECTION");
    costs = std::move(p.matrix);
  } else {
    const auto metric = parseCoordinateMetric(h.edge_weight_type);
    if (!metric)
      cursor.fail(h.ewt_at.line, h.ewt_at.column,
                  "unsupported EDGE_WEIGHT_TYPE '" + h.edge_weight_type + "'");
    if (!p.coords)
      cursor.fail(cursor.line(), 0, "EDGE_WEIGHT_TYPE " + h.edge_weight_type + " but no NODE_COORD_SECTION");
    costs.assign(nn * nn, 0.0);
    for (std::size_t i = 0; i < nn; ++i)
      for (std::size_t j = i + 1; j < nn; ++j) {
        const double d = tsplibDistance(*metric, p.x[i], p.y[i], p.x[j], p.y[j]);
        costs[i * nn + j] = d;
        costs[j * nn + i] = d;
      }
  }
  for (std::size_t i = 0; i < nn; ++i) costs[i * nn + i] = 0.0;

  std::vector<int> cluster_of_node;
  if (p.sets) {
    cluster_of_node = std::move(p.cluster_of_node);
    for (int v = 0; v < n; ++v)
      if (cluster_of_node[static_cast<std::size_t>(v)] < 0)
        cursor.fail(p.sets_line, 0, "node " + std::to_string(v + 1) + " is in no GTSP set");
  } else if (plain_tsp) {
    cluster_of_node.resize(nn);
    for (int v = 0; v < n; ++v) cluster_of_node[static_cast<std::size_t>(v)] = v;
  } else {
    cursor.fail(cursor.line(), 0, h.sets ? "missing GTSP_SET_SECTION" : "missing GTSP_SETS and GTSP_SET_SECTION");
  }
  std::string name = h.name;
  if (name.empty()) {
    const auto slash = file_name.find_last_of('/');
    name = slash == std::string::npos ? file_name : file_name.substr(slash + 1);
  }
  return Instance::fromClusterOfNode(std::move(cluster_of_node), std::move(costs), name);
}

namespace {
std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, 0, "cannot open the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}
}  // namespace

Instance readGtsplib(const std::string& path) { return parseGtsplib(readWhole(path), path); }

double forbiddenPenalty(const Instance& instance) {
  double largest = 0.0;
  for (double c : instance.costs())
    if (c < kForbidden && std::fabs(c) > largest) largest = std::fabs(c);
  // Larger than any tour of allowed edges, and rounded so the written matrix stays integral.
  return std::ceil((largest + 1.0) * static_cast<double>(instance.clusterCount() + 1));
}

std::string writeGtsplib(const Instance& instance, ForbiddenAs forbidden) {
  const int n = instance.nodeCount();
  const double penalty = forbiddenPenalty(instance);
  std::string out;
  out += "NAME : " + (instance.name().empty() ? std::string("instance") : instance.name()) + "\n";
  out += std::string("TYPE : ") + (instance.symmetric() ? "GTSP" : "AGTSP") + "\n";
  out += "COMMENT : written by bridgeinspect";
  if (instance.hasForbiddenEdges())
    out += forbidden == ForbiddenAs::kInfinity
               ? std::string("; forbidden edges are written inf")
               : "; forbidden edges cost " + std::to_string(static_cast<long long>(penalty));
  out += "\n";
  out += "DIMENSION : " + std::to_string(n) + "\n";
  out += "GTSP_SETS : " + std::to_string(instance.clusterCount()) + "\n";
  out += "EDGE_WEIGHT_TYPE : EXPLICIT\nEDGE_WEIGHT_FORMAT : FULL_MATRIX\nEDGE_WEIGHT_SECTION\n";
  char buffer[64];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double c = i == j ? 0.0 : instance.cost(i, j);
      if (c == kForbidden && forbidden == ForbiddenAs::kInfinity) {
        out += j ? " inf" : "inf";
        continue;
      }
      if (c == kForbidden) c = penalty;
      if (c == std::floor(c) && std::fabs(c) < 9e15)
        std::snprintf(buffer, sizeof buffer, "%s%lld", j ? " " : "", static_cast<long long>(c));
      else
        std::snprintf(buffer, sizeof buffer, "%s%.17g", j ? " " : "", c);
      out += buffer;
    }
    out += "\n";
  }
  out += "GTSP_SET_SECTION\n";
  for (int c = 0; c < instance.clusterCount(); ++c) {
    out += std::to_string(c + 1);
    for (int v : instance.cluster(c)) {
      out += ' ';
      out += std::to_string(v + 1);
    }
    out += " -1\n";
  }
  out += "EOF\n";
  return out;
}

void writeGtsplibFile(const Instance& instance, const std::string& path, ForbiddenAs forbidden) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw ParseError(path, 0, 0, "cannot open the file for writing");
  out << writeGtsplib(instance, forbidden);
  if (!out) throw ParseError(path, 0, 0, "write failed");
}

std::vector<int> parseTour(const std::string& text, const std::string& file_name) {
  Cursor cursor(text, file_name);
  std::optional<long> dimension;
  for (;;) {
    cursor.skipWhitespace();
    if (cursor.atEnd()) cursor.fail(cursor.line(), 0, "missing TOUR_SECTION");
    const Token key = cursor.key();
    if (key.text.empty()) cursor.failHere("expected a KEY : value line or TOUR_SECTION");
    if (key.text == "TOUR_SECTION") {
      cursor.consume(':');
      break;
    }
    if (!cursor.consume(':')) cursor.fail(key.line, key.column, "expected ':' after " + key.text);
    const std::string value = cursor.restOfLine();
    if (key.text == "DIMENSION") dimension = positiveHeaderInteger(cursor, key, value, 1000000);
  }
  std::vector<int> tour;
  for (;;) {
    const auto token = cursor.next();
    if (!token || token->text == "EOF") break;
    const long v = toInteger(cursor, *token, [] { return "TOUR_SECTION node id"; });
    if (v == -1) break;
    if (v < 1 || v > kMaxGtsplibNodes)
      cursor.fail(token->line, token->column, "node id " + token->text + " out of range");
    tour.push_back(static_cast<int>(v - 1));
  }
  if (dimension && static_cast<long>(tour.size()) != *dimension)
    cursor.fail(cursor.line(), 0, "TOUR_SECTION has " + std::to_string(tour.size()) +
                          " nodes but DIMENSION is " + std::to_string(*dimension));
  return tour;
}

std::vector<int> readTourFile(const std::string& path) { return parseTour(readWhole(path), path); }

}  // namespace bi::gtsp
