// Stage map generation: function address ranges of a guest binary -> pipeline stages.
//
// Input 1, the symbol table: `mipsel-linux-gnu-nm -C -S --defined-only -n <binary>`, lines
//   <start hex> [<size hex>] <type> <demangled name...>
// Only text symbols (t, T, w, W) count. A symbol without a size extends to the next symbol.
//
// Input 2, the rules (tools/budget/stages.rules): one rule a line, `<glob> <stage>`; the glob is
// everything before the last word and matches the demangled name (fnmatch, `*` and `?`), with or
// without a leading return type (template specialisations carry one). The first
// matching rule wins; a function matching none is in stage "other". Stage "-" means inherit (the
// caller's stage: libc, libgcc, shared utilities); "@frame" and "@dma" are the harness markers the
// plugin understands (tools/qemu_plugin/budget_plugin.c).
//
// Output: non-overlapping, sorted ranges `<start hex> <end hex> <stage>`. When several symbols
// share an address (aliases such as memcpy/__memcpy), the one a rule names (not "other") wins.
//
// Host tool code: used by tools/budget/aibo_budget.cpp and tests/budget.
#ifndef AIBO_TOOLS_BUDGET_STAGE_RULES_H
#define AIBO_TOOLS_BUDGET_STAGE_RULES_H

#include <fnmatch.h>

#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace aibo::budget {

struct Rule {
  std::string glob;
  std::string stage;
};

struct Symbol {
  std::uint64_t start = 0;
  std::uint64_t size = 0;  // 0: unknown
  std::string name;
};

struct StageRange {
  std::uint64_t start = 0;
  std::uint64_t end = 0;  // exclusive
  std::string stage;
  std::string name;
};

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

inline std::vector<Rule> parse_rules(const std::string& text) {
  std::vector<Rule> rules;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const auto sp = line.find_last_of(" \t");
    if (sp == std::string::npos) continue;
    rules.push_back(Rule{trim(line.substr(0, sp)), line.substr(sp + 1)});
  }
  return rules;
}

inline bool is_hex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos;
}

inline std::vector<Symbol> parse_nm(const std::string& text) {
  std::vector<Symbol> syms;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string a, b, c;
    if (!(ls >> a >> b) || !is_hex(a)) continue;
    Symbol s;
    s.start = std::stoull(a, nullptr, 16);
    std::string type;
    if (b.size() == 1) {
      type = b;  // "<start> <type> name": no size
    } else {
      if (!is_hex(b) || !(ls >> c)) continue;  // "<start> <size> <type> name"
      s.size = std::stoull(b, nullptr, 16);
      type = c;
    }
    if (type != "t" && type != "T" && type != "w" && type != "W") continue;
    std::string rest;
    std::getline(ls, rest);
    s.name = trim(rest);
    if (s.name.empty()) continue;
    syms.push_back(s);
  }
  return syms;
}

// The demangled name without a leading return type. nm -C prints function template
// specialisations with their return type ("void aibo::vision::f<int>(int)"), other functions
// without one, so rules are written for the bare qualified name and matched against both. The
// return type is everything up to the last space outside (), <> and [] before the first top-level
// '(' (the argument list); "operator new(...)"-style names keep their space.
inline std::string strip_return_type(const std::string& name) {
  int depth = 0;
  std::size_t space = std::string::npos;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '(' || c == '<' || c == '[') {
      if (c == '(' && depth == 0 && i > 0) break;  // the argument list
      ++depth;
    } else if ((c == ')' || c == '>' || c == ']') && depth > 0) {
      --depth;
    } else if (c == ' ' && depth == 0) {
      space = i;
    }
  }
  if (space == std::string::npos) return name;
  const std::string head = name.substr(0, space);
  const std::string op = "operator";
  if (head.size() >= op.size() && head.compare(head.size() - op.size(), op.size(), op) == 0) {
    return name;  // "operator new", "operator delete[]", conversion operators
  }
  return name.substr(space + 1);
}

inline std::string stage_of(const std::string& name, const std::vector<Rule>& rules) {
  const std::string bare = strip_return_type(name);
  for (const auto& r : rules) {
    if (fnmatch(r.glob.c_str(), name.c_str(), 0) == 0) return r.stage;
    if (bare != name && fnmatch(r.glob.c_str(), bare.c_str(), 0) == 0) return r.stage;
  }
  return "other";
}

inline std::vector<StageRange> build_stage_map(std::vector<Symbol> syms,
                                               const std::vector<Rule>& rules) {
  std::stable_sort(syms.begin(), syms.end(),
                   [](const Symbol& x, const Symbol& y) { return x.start < y.start; });
  std::vector<StageRange> out;
  for (std::size_t i = 0; i < syms.size();) {
    // All symbols at this address: pick the one a rule names.
    std::size_t j = i;
    StageRange best{syms[i].start, 0, stage_of(syms[i].name, rules), syms[i].name};
    std::uint64_t size = syms[i].size;
    for (++j; j < syms.size() && syms[j].start == syms[i].start; ++j) {
      size = std::max(size, syms[j].size);
      const std::string st = stage_of(syms[j].name, rules);
      if (best.stage == "other" && st != "other") best = {syms[j].start, 0, st, syms[j].name};
    }
    const std::uint64_t next = j < syms.size() ? syms[j].start : syms[i].start + size;
    std::uint64_t end = size ? syms[i].start + size : next;
    end = std::min(end, next);  // nested or overlapping symbols: the later one takes over
    if (end > best.start) {
      best.end = end;
      out.push_back(best);
    }
    i = j;
  }
  return out;
}

inline std::string format_stage_map(const std::vector<StageRange>& ranges) {
  std::ostringstream o;
  o << "# stage map: <start> <end> <stage> <function> (tools/budget/stage_rules.h)\n";
  for (const auto& r : ranges) {
    o << std::hex << r.start << ' ' << r.end << std::dec << ' ' << r.stage << ' ' << r.name
      << '\n';
  }
  return o.str();
}

}  // namespace aibo::budget

#endif
