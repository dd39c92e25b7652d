#include "yaml_patch.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <vector>

#include "cell_files.hpp"

namespace cellmap::serve {

using json = nlohmann::ordered_json;

namespace {

// The old text by lines, and where its entries' contents end (a comment or blank line after an entry is not
// part of it).
class Text {
 public:
  explicit Text(const std::string& s) : s_(s) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i] == '\n') starts_.push_back(i + 1);
    if (starts_.back() == s.size() && s.size() > 0) starts_.pop_back();
  }
  int lines() const { return static_cast<int>(starts_.size()); }
  std::size_t line_start(int l) const { return l < lines() ? starts_[l] : s_.size(); }
  std::size_t line_end(int l) const {  // after its newline
    return l + 1 < lines() ? starts_[l + 1] : s_.size();
  }
  std::size_t line_stop(int l) const {  // before its newline
    const std::size_t e = line_end(l);
    return e > line_start(l) && s_[e - 1] == '\n' ? e - 1 : e;
  }
  int line_of(std::size_t pos) const {
    return static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), pos) - starts_.begin()) - 1;
  }

  // Where a line's content ends, from `from` on: before a comment (a # at the start or after a blank, outside
  // quotes) and trailing blanks; `from` when there is none.
  std::size_t content_end_of_line(int l, std::size_t from) const {
    const std::size_t e = line_end(l);
    std::size_t last = from;
    char quote = 0;
    for (std::size_t i = line_start(l); i < e && s_[i] != '\n'; ++i) {
      const char c = s_[i];
      if (quote) {
        if (c == quote) quote = 0;
        else if (c == '\\' && quote == '"') ++i;
        continue;
      }
      if (c == '#' && (i == line_start(l) || s_[i - 1] == ' ' || s_[i - 1] == '\t')) break;
      if (i >= from && (c == '"' || c == '\'')) quote = c;
      if (i >= from && c != ' ' && c != '\t' && c != '\r') last = i + 1;
    }
    return last;
  }

  // The end of an entry that starts at `from` and runs at most to line `limit` (exclusive): after its last
  // character that is neither a comment nor a blank.
  std::size_t content_end(std::size_t from, int limit) const {
    std::size_t end = from;
    for (int l = line_of(from); l < std::max(limit, line_of(from) + 1); ++l)
      end = std::max(end, content_end_of_line(l, l == line_of(from) ? from : line_start(l)));
    return end;
  }

  // The ':' after a block mapping key that starts at `pos`, outside quotes; npos when not on that line.
  std::size_t colon_after(std::size_t pos) const {
    char quote = 0;
    for (std::size_t i = pos; i < s_.size() && s_[i] != '\n'; ++i) {
      const char c = s_[i];
      if (quote) {
        if (c == quote) quote = 0;
        continue;
      }
      if (c == '"' || c == '\'') quote = c;
      else if (c == ':' && (i + 1 == s_.size() || s_[i + 1] == ' ' || s_[i + 1] == '\n' || s_[i + 1] == '\r'))
        return i;
    }
    return std::string::npos;
  }

  const std::string& str() const { return s_; }

 private:
  const std::string& s_;
  std::vector<std::size_t> starts_;
};

// One change to the old text: [begin, end) becomes `text`. Splices are made in text order.
struct Splice {
  std::size_t begin, end;
  std::string text;
};

std::string spliced(const std::string& s, const std::vector<Splice>& splices) {
  std::string out;
  std::size_t at = 0;
  for (const auto& sp : splices) {
    out.append(s, at, sp.begin - at);
    out += sp.text;
    at = sp.end;
  }
  out.append(s, at, std::string::npos);
  return out;
}

// The block form of a list value, each item on its own line, as the generated files are.
std::string block_list(const json& items, std::string (*flow)(const json&)) {
  std::string s;
  for (const auto& e : items) s += "\n  - " + flow(e);
  return s;
}

// Which old items equal which new ones: the longest common subsequence (prefix and suffix only when the lists
// are too long for the table).
std::vector<int> match_items(const std::vector<json>& a, const json& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<int> to(n, -1);
  if (n * m > 4'000'000) {
    std::size_t p = 0, q = 0;
    while (p < n && p < m && a[p] == b[p]) to[p] = static_cast<int>(p), ++p;
    while (q < n - p && q < m - p && a[n - 1 - q] == b[m - 1 - q]) to[n - 1 - q] = static_cast<int>(m - 1 - q), ++q;
    return to;
  }
  std::vector<std::vector<int>> L(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      L[i][j] = a[i] == b[j] ? L[i + 1][j + 1] + 1 : std::max(L[i + 1][j], L[i][j + 1]);
  for (std::size_t i = 0, j = 0; i < n && j < m;) {
    if (a[i] == b[j]) to[i++] = static_cast<int>(j++);
    else if (L[i + 1][j] >= L[i][j + 1]) ++i;
    else ++j;
  }
  return to;
}

// The splices that turn the block list `seq` (its entry ending before line `limit`) into `items`.
void patch_list(const Text& t, const YAML::Node& seq, int limit, const json& items, std::string (*flow)(const json&),
                std::vector<Splice>& out) {
  struct Old {
    std::size_t begin, end;  // the item's content
    int first, last;         // its lines
    json value;
  };
  std::vector<Old> old;
  std::vector<json> values;
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const auto mark = seq[i].Mark();
    Old o;
    o.begin = static_cast<std::size_t>(mark.pos);
    o.first = t.line_of(o.begin);
    old.push_back(o);
  }
  for (std::size_t i = 0; i < old.size(); ++i) {
    old[i].end = t.content_end(old[i].begin, i + 1 < old.size() ? old[i + 1].first : limit);
    old[i].last = t.line_of(old[i].end > old[i].begin ? old[i].end - 1 : old[i].begin);
    old[i].value = yaml_to_json(seq[i]);
    values.push_back(old[i].value);
  }
  const std::string prefix = t.str().substr(t.line_start(old[0].first), old[0].begin - t.line_start(old[0].first));
  const auto to = match_items(values, items);
  std::size_t anchor = t.line_start(old[0].first);  // where a new item goes: after the last old one passed
  std::size_t next = 0;                             // the next new item to place
  auto insert_until = [&](std::size_t j) {
    for (; next < j; ++next) out.push_back({anchor, anchor, prefix + flow(items[next]) + "\n"});
  };
  for (std::size_t i = 0; i < old.size(); ++i) {
    if (to[i] >= 0) {
      insert_until(static_cast<std::size_t>(to[i]));
      next = static_cast<std::size_t>(to[i]) + 1;
    } else {
      // Unmatched: the next new item not matched later takes its place, or it goes.
      const std::size_t bound = [&] {
        for (std::size_t k = i + 1; k < old.size(); ++k)
          if (to[k] >= 0) return static_cast<std::size_t>(to[k]);
        return items.size();
      }();
      if (next < bound) out.push_back({old[i].begin, old[i].end, flow(items[next++])});
      else out.push_back({t.line_start(old[i].first), t.line_end(old[i].last), ""});
    }
    anchor = t.line_end(old[i].last);
  }
  if (anchor == t.str().size() && !t.str().empty() && t.str().back() != '\n') {
    if (next < items.size()) out.push_back({anchor, anchor, "\n"});
  }
  insert_until(items.size());
}

}  // namespace

std::optional<std::string> patch_yaml(const std::string& old_text, const json& doc, const std::string& list,
                                      std::string (*flow)(const json&)) {
  YAML::Node root;
  try {
    root = YAML::Load(old_text);
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  if (!root.IsMap() || root.Style() == YAML::EmitterStyle::Flow || !doc.is_object()) return std::nullopt;
  const Text t(old_text);
  struct Entry {
    std::string key;
    YAML::Node value;
    std::size_t colon;
    int line;
  };
  std::vector<Entry> entries;
  for (const auto& kv : root) {
    if (!kv.first.IsScalar()) return std::nullopt;
    const std::size_t colon = t.colon_after(static_cast<std::size_t>(kv.first.Mark().pos));
    if (colon == std::string::npos) return std::nullopt;
    entries.push_back({kv.first.Scalar(), kv.second, colon, t.line_of(colon)});
  }
  std::vector<Splice> splices;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    const int limit = i + 1 < entries.size() ? entries[i + 1].line : t.lines();
    const std::size_t end = t.content_end(e.colon + 1, limit);
    if (!doc.contains(e.key)) {  // gone: its lines go
      splices.push_back({t.line_start(e.line), t.line_end(t.line_of(end > e.colon ? end - 1 : e.colon)), ""});
      continue;
    }
    const json& v = doc[e.key];
    if (yaml_to_json(e.value) == v) continue;
    if (e.key == list && e.value.IsSequence() && e.value.Style() != YAML::EmitterStyle::Flow && e.value.size() > 0 &&
        v.is_array() && !v.empty())
      patch_list(t, e.value, limit, v, flow, splices);
    else  // a value over several lines goes with its comments; one on the key's line keeps the comment after it
      splices.push_back({e.colon + 1, t.line_of(end) == e.line ? end : t.line_stop(t.line_of(end - 1)),
                         e.key == list && v.is_array() && !v.empty() ? block_list(v, flow) : " " + flow(v)});
  }
  std::string tail;
  for (const auto& [k, v] : doc.items()) {
    if (std::any_of(entries.begin(), entries.end(), [&](const Entry& e) { return e.key == k; })) continue;
    tail += k + ":" + (k == list && v.is_array() && !v.empty() ? block_list(v, flow) : " " + flow(v)) + "\n";
  }
  std::stable_sort(splices.begin(), splices.end(), [](const Splice& a, const Splice& b) { return a.begin < b.begin; });
  for (std::size_t i = 1; i < splices.size(); ++i)
    if (splices[i].begin < splices[i - 1].end) return std::nullopt;
  std::string out = spliced(old_text, splices);
  if (!tail.empty()) out += (out.empty() || out.back() == '\n' ? "" : "\n") + tail;
  // The patched text must read back as the document (key order aside).
  try {
    if (nlohmann::json::parse(yaml_to_json(YAML::Load(out)).dump()) != nlohmann::json::parse(doc.dump())) return std::nullopt;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  return out;
}

}  // namespace cellmap::serve
