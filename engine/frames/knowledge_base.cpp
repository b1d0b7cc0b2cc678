#include "engine/frames/knowledge_base.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "engine/frames/frame_loader.hpp"
#include "engine/frames/inheritance.hpp"
#include "engine/frames/suggest.hpp"

namespace apo::frames {

namespace fs = std::filesystem;

KnowledgeBase::KnowledgeBase() : symbols_(std::make_unique<SymbolTable>()) {}
KnowledgeBase::KnowledgeBase(KnowledgeBase&&) noexcept = default;
KnowledgeBase& KnowledgeBase::operator=(KnowledgeBase&&) noexcept = default;
KnowledgeBase::~KnowledgeBase() = default;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path.string()}, "cannot read the frame file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool before(const SourceLocation& a, const SourceLocation& b) {
  if (a.file != b.file) return a.file < b.file;
  if (a.line != b.line) return a.line < b.line;
  return a.column < b.column;
}

[[noreturn]] void throw_first(std::vector<Diagnostic> diagnostics) {
  std::vector<Diagnostic> errors;
  for (auto& d : diagnostics) {
    if (d.severity == Diagnostic::Severity::kError) errors.push_back(std::move(d));
  }
  std::stable_sort(errors.begin(), errors.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return before(a.where, b.where); });
  std::string message = errors.front().message;
  if (errors.size() > 1) {
    message += " (and " + std::to_string(errors.size() - 1) + " more problems: run 'apo kb check')";
  }
  throw InputError(errors.front().where, message);
}

}  // namespace

KnowledgeBase KnowledgeBase::load(const fs::path& dir) {
  std::vector<Diagnostic> diagnostics;
  KnowledgeBase kb = load(dir, diagnostics);
  if (has_errors(diagnostics)) throw_first(std::move(diagnostics));
  return kb;
}

KnowledgeBase KnowledgeBase::load(const fs::path& dir, std::vector<Diagnostic>& diagnostics) {
  if (!fs::is_directory(dir)) throw InputError({dir.string()}, "knowledge base folder does not exist");
  // Every *.yaml file below dir, in path order, so that loading is deterministic.
  std::vector<fs::path> paths;
  for (const auto& entry :
       fs::recursive_directory_iterator(dir, fs::directory_options::follow_directory_symlink)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<std::pair<std::string, std::string>> files;
  files.reserve(paths.size());
  for (const auto& p : paths) files.emplace_back(p.string(), read_file(p));
  return from_texts(files, diagnostics);
}

KnowledgeBase KnowledgeBase::from_text(std::string_view yaml, const std::string& file) {
  std::vector<Diagnostic> diagnostics;
  KnowledgeBase kb = from_texts({{file, std::string(yaml)}}, diagnostics);
  if (has_errors(diagnostics)) throw_first(std::move(diagnostics));
  return kb;
}

KnowledgeBase KnowledgeBase::from_texts(const std::vector<std::pair<std::string, std::string>>& files,
                                        std::vector<Diagnostic>& diagnostics) {
  KnowledgeBase kb;
  for (const auto& [file, text] : files) {
    kb.files_.push_back(file);
    for (auto& frame : detail::parse_frames(text, file, diagnostics)) {
      // A second frame of the same name is an error; the first one stays.
      auto it = kb.by_name_.find(frame->name());
      if (it != kb.by_name_.end()) {
        diagnostics.push_back({Diagnostic::Severity::kError, frame->where(),
                               "duplicate frame '" + frame->name() + "' (first defined at " +
                                   kb.frames_[it->second]->where().str() + ")"});
        continue;
      }
      frame->id_ = static_cast<FrameId>(kb.frames_.size());
      kb.frames_.push_back(std::move(frame));
      kb.by_name_.emplace(kb.frames_.back()->name(), kb.frames_.back()->id_);
    }
  }
  kb.link(diagnostics);
  return kb;
}

void KnowledgeBase::link(std::vector<Diagnostic>& diagnostics) {
  const std::size_t n = frames_.size();
  // Intern the slot names demon arguments bind to, and number the demon facets (for per-run caches).
  for (auto& f : frames_) {
    for (SlotDefinition& def : f->own_slots_) {
      symbols_->intern(def.name);
      for (DemonArgumentBinding& b : def.args) {
        if (b.is_slot) b.slot_id = symbols_->intern(b.slot);
      }
      if (def.if_needed) def.if_needed->id = static_cast<std::uint32_t>(demon_calls_++);
      if (def.if_added) def.if_added->id = static_cast<std::uint32_t>(demon_calls_++);
    }
  }
  // Resolve parent names; unknown ones are reported and left out.
  std::vector<std::vector<FrameId>> parents(n);
  std::vector<std::vector<SourceLocation>> parent_where(n);
  for (auto& f : frames_) {
    for (std::size_t i = 0; i < f->parent_names_.size(); ++i) {
      auto it = by_name_.find(f->parent_names_[i]);
      if (it == by_name_.end()) {
        diagnostics.push_back({Diagnostic::Severity::kError, f->parent_where_[i],
                               "unknown parent '" + f->parent_names_[i] + "' of frame '" + f->name() + "'" +
                                   did_you_mean(f->parent_names_[i], names())});
        continue;
      }
      parents[f->id_].push_back(it->second);
      parent_where[f->id_].push_back(f->parent_where_[i]);
    }
  }

  // Order the frames parents first (depth-first), cutting and reporting every is-a cycle.
  std::vector<int> colour(n, 0);  // 0 new, 1 on the stack, 2 done.
  std::vector<FrameId> order, stack;
  order.reserve(n);
  auto visit = [&](auto&& self, FrameId id) -> void {
    colour[id] = 1;
    stack.push_back(id);
    for (std::size_t i = 0; i < parents[id].size();) {
      const FrameId p = parents[id][i];
      if (colour[p] == 1) {
        std::string chain;
        auto from = std::find(stack.begin(), stack.end(), p);
        for (auto it = from; it != stack.end(); ++it) chain += frames_[*it]->name() + " -> ";
        chain += frames_[p]->name();
        diagnostics.push_back({Diagnostic::Severity::kError, parent_where[id][i], "is-a cycle: " + chain});
        parents[id].erase(parents[id].begin() + static_cast<std::ptrdiff_t>(i));
        parent_where[id].erase(parent_where[id].begin() + static_cast<std::ptrdiff_t>(i));
        continue;
      }
      if (colour[p] == 0) self(self, p);
      ++i;
    }
    stack.pop_back();
    colour[id] = 2;
    order.push_back(id);
  };
  for (FrameId id = 0; id < n; ++id) {
    if (colour[id] == 0) visit(visit, id);
  }

  // Linearise each frame (C3) after its parents, then gather its effective slots.
  std::vector<std::vector<FrameId>> lin(n);
  for (FrameId id : order) {
    Frame& f = *frames_[id];
    for (FrameId p : parents[id]) f.parents_.push_back(frames_[p].get());
    std::vector<std::vector<FrameId>> parent_lins;
    for (FrameId p : parents[id]) parent_lins.push_back(lin[p]);
    auto result = c3_linearise(id, parents[id], parent_lins);
    if (!result) {
      std::string names;
      for (FrameId p : parents[id]) names += (names.empty() ? "" : ", ") + frames_[p]->name();
      diagnostics.push_back({Diagnostic::Severity::kError, f.where(),
                             "cannot linearise frame '" + f.name() + "': the orders of its parents (" +
                                 names + ") contradict each other"});
      // Fall back to depth-first order without repeats so that the rest can still be checked.
      std::vector<FrameId> fallback{id};
      for (FrameId p : parents[id]) {
        for (FrameId a : lin[p]) {
          if (std::find(fallback.begin(), fallback.end(), a) == fallback.end()) fallback.push_back(a);
        }
      }
      result = std::move(fallback);
    }
    lin[id] = std::move(*result);
    f.ancestors_.assign(n, false);
    for (FrameId a : lin[id]) {
      f.linearisation_.push_back(frames_[a].get());
      f.ancestors_[a] = true;
    }
    // Effective slots: own slots first, then inherited ones; each facet from the first frame giving it.
    f.symbols_ = symbols_.get();
    for (const Frame* a : f.linearisation_) {
      for (const SlotDefinition& def : a->own_slots_) {
        const SlotId slot_id = symbols_->intern(def.name);
        int at = f.slot_index(slot_id);
        if (at < 0) {
          at = static_cast<int>(f.slots_.size());
          f.slots_.push_back(EffectiveSlot{def.name});
          f.slots_.back().first = &def;
          f.slots_.back().id = slot_id;
          f.add_to_layout(slot_id, static_cast<std::uint32_t>(at));
        }
        EffectiveSlot& e = f.slots_[static_cast<std::size_t>(at)];
        if (def.value && !e.value) e.value = &def;
        if (def.default_value && !e.default_value) e.default_value = &def;
        if (def.if_needed && !e.if_needed) e.if_needed = &def;
        if (def.if_added && !e.if_added) e.if_added = &def;
        if (def.type && !e.type) e.type = &def;
        if (def.doc && !e.doc) e.doc = &def;
        if (def.required && !e.required) e.required = &def;
        if (def.units && !e.units) e.units = &def;
      }
    }
  }

  // The name-sorted view.
  sorted_.clear();
  for (const auto& f : frames_) sorted_.push_back(f.get());
  std::sort(sorted_.begin(), sorted_.end(),
            [](const Frame* a, const Frame* b) { return a->name() < b->name(); });
}

const Frame* KnowledgeBase::find(std::string_view name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : frames_[it->second].get();
}

const Frame& KnowledgeBase::frame(std::string_view name) const {
  const Frame* f = find(name);
  if (f == nullptr)
    throw InputError({}, "unknown frame '" + std::string(name) + "'" + did_you_mean(name, names()));
  return *f;
}

std::vector<std::string> KnowledgeBase::names() const {
  std::vector<std::string> out;
  out.reserve(frames_.size());
  for (const auto& f : frames_) out.push_back(f->name());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const Frame*> KnowledgeBase::descendants(const Frame& ancestor) const {
  std::vector<const Frame*> out;
  for (const Frame* f : sorted_) {
    if (f != &ancestor && f->is_a(ancestor)) out.push_back(f);
  }
  return out;
}

}  // namespace apo::frames
