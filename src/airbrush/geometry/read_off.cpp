// OFF reader, with the COFF, NOFF, CNOFF, STOFF and 4OFF header variants (ASCII).
//
// Written here rather than taken from assimp because assimp 5.2 silently accepts out-of-range face indices in
// OFF files, and the format is small: a keyword, counts, then one vertex or face a line.
#include <vector>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"
#include "airbrush/geometry/internal/mesh_readers.h"
#include "airbrush/geometry/internal/text_scanner.h"

namespace airbrush::detail {
namespace {

// Splits text into non-empty lines with '#' comments removed.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view l = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      if (auto hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
      if (l.find_first_not_of(" \t\r\f\v") == std::string_view::npos) continue;
      line = l;
      ++number_;
      return true;
    }
    return false;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

}  // namespace

Mesh read_off(std::string_view bytes, const std::string& where) {
  LineReader lines(bytes);
  std::string_view line;
  if (!lines.next(line)) throw Error(where, "empty OFF file");
  TextScanner first(line, where);
  const std::string keyword(first.next_word().value_or(""));
  const bool is_off = keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0 &&
                      keyword.find_first_not_of("STCN4nOF") == std::string::npos;
  if (!is_off) throw Error(where, "not an OFF file (first keyword is '" + keyword.substr(0, 16) + "')");
  if (keyword.find('4') != std::string::npos || keyword.find('n') != std::string::npos)
    throw Error(where, "only 3-D OFF files are supported, not " + keyword);
  if (auto rest = first.next_word(); rest && *rest == "BINARY")
    throw Error(where, "binary OFF is not supported");

  // The counts may follow the keyword on its line, or stand on the next.
  std::string_view counts_line = line.substr(line.find(keyword) + keyword.size());
  if (counts_line.find_first_not_of(" \t\r") == std::string_view::npos) {
    if (!lines.next(counts_line)) throw Error(where, "file is truncated before the vertex and face counts");
  }
  TextScanner counts(counts_line, where);
  const double nv = counts.next_number("the vertex count");
  const double nf = counts.next_number("the face count");
  constexpr double kMax = static_cast<double>(kMaxMeshElements);
  if (!is_whole_in(nv, kMax) || !is_whole_in(nf, kMax))
    throw Error(where, "impossible vertex or face count (a whole number up to " +
                           std::to_string(kMaxMeshElements) + " each)");
  // Every vertex line takes at least 6 bytes ("0 0 0\n") and every face line 8: refuse counts that cannot
  // fit.
  if (nv * 6 + nf * 8 > static_cast<double>(bytes.size()))
    throw Error(where, "file is truncated: the header claims " + std::to_string(static_cast<long long>(nv)) +
                           " vertices and " + std::to_string(static_cast<long long>(nf)) + " faces");

  Mesh mesh;
  mesh.positions.resize(static_cast<std::size_t>(nv));
  for (auto& p : mesh.positions) {
    if (!lines.next(line)) throw Error(where, "file is truncated in the vertex list");
    TextScanner s(line, where);
    p.x = static_cast<float>(s.next_number("a vertex"));
    p.y = static_cast<float>(s.next_number("a vertex"));
    p.z = static_cast<float>(s.next_number("a vertex"));
  }
  mesh.triangles.reserve(static_cast<std::size_t>(nf));
  std::vector<std::uint32_t> poly;
  for (std::size_t f = 0; f < static_cast<std::size_t>(nf); ++f) {
    if (!lines.next(line)) throw Error(where, "file is truncated in the face list");
    TextScanner s(line, where);
    const double n = s.next_number("a face");
    if (!is_whole_in(n, 1.0e6)) throw Error(where, "face " + std::to_string(f) + " has a bad vertex count");
    poly.clear();
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
      const double idx = s.next_number("a face");
      if (!is_whole_in(idx, nv - 1))
        throw Error(where, "face " + std::to_string(f) + " has an out-of-range vertex index");
      poly.push_back(static_cast<std::uint32_t>(idx));
    }
    if (poly.size() < 3) {
      ++mesh.skipped_primitives;
      continue;
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      mesh.triangles.push_back({poly[0], poly[k], poly[k + 1]});
  }
  return mesh;
}

}  // namespace airbrush::detail
