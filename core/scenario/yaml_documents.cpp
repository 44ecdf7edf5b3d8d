#include "scenario/yaml_documents.h"

#include <yaml-cpp/eventhandler.h>

#include <optional>
#include <sstream>

namespace shoal::scenario_yaml {
namespace {

// Where a document's root node starts, and whether it is empty (null).
class RootMark : public YAML::EventHandler {
 public:
  std::optional<YAML::Mark> root;
  bool empty = true;

  void OnDocumentStart(const YAML::Mark&) override {
    depth_ = 0;
    root.reset();
    empty = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m, true); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m, false); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(m, false);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m, false);
    ++depth_;
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(m, false);
    ++depth_;
  }
  void OnMapEnd() override { --depth_; }

 private:
  void node(const YAML::Mark& m, bool null) {
    if (depth_ > 0 || root) return;
    root = m;
    empty = null;
  }
  int depth_ = 0;
};

}  // namespace

Documents load_documents(const std::string& text) {
  Documents out;
  out.first = YAML::Load(text);
  std::istringstream in(text);
  YAML::Parser parser(in);
  RootMark doc;
  for (bool first = true; parser.HandleNextDocument(doc); first = false) {
    if (!first) out.others.push_back(doc.root.value_or(YAML::Mark()));
    if (doc.empty) break;  // the end of the text, or yaml-cpp about to loop
  }
  return out;
}

}  // namespace shoal::scenario_yaml
