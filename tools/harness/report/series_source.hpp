#pragma once
// Where a report section reads its cases' outputs: the golden folders (the quick audit shows the
// reviewed results) or the run folders of `ttdyn paper` (results made from scratch). Both hold
// <root>/<case-id>/{series,metrics}.csv, so a section reads either; the source's name goes into
// its captions and notes, with the command that makes a missing folder.
#include <string>

namespace ttdyn::harness::report {

struct SeriesSource {
  std::string root;
  std::string name = "golden";  // "golden series of …", "golden/<id> absent"
  // What makes a missing folder, "{}" standing for the case spec.
  std::string remedy = "`ttdyn golden update {}`";
  // The tiers whose folders the sections look for (the paper's quick page: the quick one only).
  bool quick_tier = true, full_tier = true;

  // A folder's name for a note ("golden/V1v-quick").
  std::string folder(const std::string& id) const { return name + "/" + id; }
  std::string remedy_for(const std::string& spec) const {
    const auto at = remedy.find("{}");
    return at == std::string::npos ? remedy : remedy.substr(0, at) + spec + remedy.substr(at + 2);
  }
};

}  // namespace ttdyn::harness::report
