#include "engine/frames/knowledge_base.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>

#include "engine/core/input_file.hpp"
#include "engine/frames/frame_loader.hpp"
#include "engine/frames/detail/inheritance.hpp"
#include "engine/frames/limits.hpp"
#include "engine/frames/suggest.hpp"

namespace apo::frames {

namespace fs = std::filesystem;

KnowledgeBase::KnowledgeBase() : symbols_(std::make_unique<SymbolTable>()) {}
KnowledgeBase::KnowledgeBase(KnowledgeBase&&) noexcept = default;
KnowledgeBase& KnowledgeBase::operator=(KnowledgeBase&&) noexcept = default;
KnowledgeBase::~KnowledgeBase() = default;

namespace {

// The (device, inode) of a folder, which names it whatever path reaches it.
using FolderId = std::pair<dev_t, ino_t>;

// Every *.yaml path below `root`, following symbolic links to folders, in no particular order. A link
// back to a folder above it (a loop, which the standard directory iterator follows until the system
// says "too many levels of symbolic links"), a link loop, or a folder that cannot be listed is an
// apo::InputError naming the path. Iterative: the depth of folders is the user's.
std::vector<fs::path> yaml_files_below(const fs::path& root) {
  struct Pending {
    fs::path dir;
    std::vector<FolderId> chain;  // The folders from root down to dir, dir included.
  };
  auto folder_id = [](const fs::path& p, struct stat& st) {
    if (::stat(p.c_str(), &st) != 0) {
      const int error = errno;
      throw InputError({p.string()}, error == ELOOP
                                         ? "the knowledge base folder holds a loop of symbolic links"
                                         : std::string("cannot examine a path of the knowledge "
                                                       "base folder (") +
                                               std::strerror(error) + ")");
    }
    return FolderId{st.st_dev, st.st_ino};
  };
  std::vector<fs::path> out;
  struct stat st {};
  std::vector<Pending> pending{{root, {folder_id(root, st)}}};
  while (!pending.empty()) {
    Pending at = std::move(pending.back());
    pending.pop_back();
    std::error_code ec;
    for (fs::directory_iterator it(at.dir, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path& p = it->path();
      const bool yaml = p.extension() == ".yaml";
      if (::stat(p.c_str(), &st) != 0) {
        // A dangling link that is not a frame file is none of the loader's business; a loop is.
        if (errno == ELOOP || yaml) folder_id(p, st);
        continue;
      }
      if (S_ISDIR(st.st_mode)) {
        const FolderId id{st.st_dev, st.st_ino};
        if (std::find(at.chain.begin(), at.chain.end(), id) != at.chain.end()) {
          throw InputError({p.string()},
                           "the knowledge base folder holds a loop of symbolic links: this folder is also "
                           "one of the folders that hold it");
        }
        Pending next{p, at.chain};
        next.chain.push_back(id);
        pending.push_back(std::move(next));
      } else if (yaml) {
        out.push_back(p);  // read_input_file refuses what is not a regular file, by name.
      }
    }
    if (ec) {
      throw InputError({at.dir.string()},
                       "cannot list a folder of the knowledge base (" + ec.message() + ")");
    }
  }
  return out;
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
  std::error_code ec;  // Not the throwing form: a link loop there is the user's, not an internal error.
  if (!fs::is_directory(dir, ec)) {
    throw InputError({dir.string()}, ec.value() == ELOOP
                                         ? "the knowledge base folder is a loop of symbolic links"
                                         : "knowledge base folder does not exist");
  }
  // Every *.yaml file below dir, in path order, so that loading is deterministic.
  std::vector<fs::path> paths = yaml_files_below(dir);
  std::sort(paths.begin(), paths.end());
  std::vector<std::pair<std::string, std::string>> files;
  files.reserve(paths.size());
  for (const auto& p : paths) {
    files.emplace_back(p.string(), core::read_input_file(p, "frame file", kMaxFrameFileBytes));
  }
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
      if (kb.frames_.size() == kMaxFrames) {
        diagnostics.push_back({Diagnostic::Severity::kError, frame->where(),
                               "more than " + std::to_string(kMaxFrames) +
                                   " frames (the limit of a knowledge base): frame '" + frame->name() +
                                   "' and those after it are left out"});
        break;
      }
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

namespace {

// The resolved parents of each frame, indexed by FrameId, with where each is written.
struct ParentLinks {
  std::vector<std::vector<FrameId>> ids;
  std::vector<std::vector<SourceLocation>> where;

  void erase(FrameId id, std::size_t i) {
    ids[id].erase(ids[id].begin() + static_cast<std::ptrdiff_t>(i));
    where[id].erase(where[id].begin() + static_cast<std::ptrdiff_t>(i));
  }
};

// The frames, parents first (depth-first), cutting and reporting every is-a cycle. An explicit stack,
// not recursion: the depth of is-a is the user's (a 10^5-deep chain overflowed the call stack).
std::vector<FrameId> parents_first(const std::vector<std::unique_ptr<Frame>>& frames, ParentLinks& links,
                                   std::vector<Diagnostic>& diagnostics) {
  const std::size_t n = frames.size();
  std::vector<std::uint8_t> colour(n, 0);  // 0 new, 1 on the stack, 2 done.
  std::vector<std::size_t> next_parent(n, 0);
  std::vector<FrameId> order, stack;
  order.reserve(n);
  for (FrameId root = 0; root < n; ++root) {
    if (colour[root] != 0) continue;
    colour[root] = 1;
    stack.push_back(root);
    while (!stack.empty()) {
      const FrameId id = stack.back();
      std::size_t& i = next_parent[id];
      if (i == links.ids[id].size()) {
        stack.pop_back();
        colour[id] = 2;
        order.push_back(id);
        continue;
      }
      const FrameId p = links.ids[id][i];
      if (colour[p] == 1) {
        std::string chain;
        auto from = std::find(stack.begin(), stack.end(), p);
        for (auto it = from; it != stack.end(); ++it) chain += frames[*it]->name() + " -> ";
        chain += frames[p]->name();
        diagnostics.push_back({Diagnostic::Severity::kError, links.where[id][i], "is-a cycle: " + chain});
        links.erase(id, i);
        continue;
      }
      ++i;
      if (colour[p] == 0) {
        colour[p] = 1;
        stack.push_back(p);
      }
    }
  }
  return order;
}

// Bounds the length of is-a chains before linearising: a frame's linearisation is as long as its chain,
// so a long chain costs its length squared. The first frame past the limit is reported; it and every
// frame deeper lose their parents, so that the rest can still be checked.
void bound_is_a_depth(const std::vector<std::unique_ptr<Frame>>& frames, const std::vector<FrameId>& order,
                      ParentLinks& links, std::vector<Diagnostic>& diagnostics) {
  std::vector<std::size_t> depth(frames.size(), 1);
  for (FrameId id : order) {
    for (FrameId p : links.ids[id]) depth[id] = std::max(depth[id], depth[p] + 1);
    if (depth[id] <= kMaxIsADepth) continue;
    if (depth[id] == kMaxIsADepth + 1) {
      diagnostics.push_back({Diagnostic::Severity::kError, frames[id]->where(),
                             "frame '" + frames[id]->name() + "' ends an is-a chain of more than " +
                                 std::to_string(kMaxIsADepth) + " frames (the limit of a knowledge base)"});
    }
    links.ids[id].clear();
    links.where[id].clear();
  }
}

// The C3 linearisation of frame `id` from its parents' (`lin`); when their orders contradict each other
// (reported), depth-first order without repeats, so that the rest can still be checked.
std::vector<FrameId> linearise(FrameId id, const std::vector<std::unique_ptr<Frame>>& frames,
                               const std::vector<FrameId>& parents,
                               const std::vector<std::vector<FrameId>>& lin,
                               std::vector<Diagnostic>& diagnostics) {
  std::vector<std::vector<FrameId>> parent_lins;
  for (FrameId p : parents) parent_lins.push_back(lin[p]);
  if (auto result = c3_linearise(id, parents, parent_lins)) return std::move(*result);
  std::string names;
  for (FrameId p : parents) names += (names.empty() ? "" : ", ") + frames[p]->name();
  diagnostics.push_back({Diagnostic::Severity::kError, frames[id]->where(),
                         "cannot linearise frame '" + frames[id]->name() + "': the orders of its parents (" +
                             names + ") contradict each other"});
  std::vector<FrameId> fallback{id};
  for (FrameId p : parents) {
    for (FrameId a : lin[p]) {
      if (std::find(fallback.begin(), fallback.end(), a) == fallback.end()) fallback.push_back(a);
    }
  }
  return fallback;
}

}  // namespace

void KnowledgeBase::intern_slot_names() {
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
}

void KnowledgeBase::inherit(Frame& f, const std::vector<FrameId>& parents, const std::vector<FrameId>& lin) {
  for (FrameId p : parents) f.parents_.push_back(frames_[p].get());
  f.linearisation_.reserve(lin.size());
  for (FrameId a : lin) f.linearisation_.push_back(frames_[a].get());
  f.ancestors_ = lin;
  std::sort(f.ancestors_.begin(), f.ancestors_.end());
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

void KnowledgeBase::link(std::vector<Diagnostic>& diagnostics) {
  const std::size_t n = frames_.size();
  intern_slot_names();
  // Resolve parent names; unknown ones are reported and left out.
  ParentLinks links{std::vector<std::vector<FrameId>>(n), std::vector<std::vector<SourceLocation>>(n)};
  std::optional<std::vector<std::string>> all_names;  // For suggestions; made once, when first needed.
  for (auto& f : frames_) {
    for (std::size_t i = 0; i < f->parent_names_.size(); ++i) {
      auto it = by_name_.find(f->parent_names_[i]);
      if (it == by_name_.end()) {
        if (!all_names) all_names = names();
        diagnostics.push_back({Diagnostic::Severity::kError, f->parent_where_[i],
                               "unknown parent '" + f->parent_names_[i] + "' of frame '" + f->name() + "'" +
                                   did_you_mean(f->parent_names_[i], *all_names)});
        continue;
      }
      links.ids[f->id_].push_back(it->second);
      links.where[f->id_].push_back(f->parent_where_[i]);
    }
  }
  const std::vector<FrameId> order = parents_first(frames_, links, diagnostics);
  bound_is_a_depth(frames_, order, links, diagnostics);

  // Linearise each frame (C3) after its parents, then gather its effective slots.
  std::vector<std::vector<FrameId>> lin(n);
  for (FrameId id : order) {
    lin[id] = linearise(id, frames_, links.ids[id], lin, diagnostics);
    inherit(*frames_[id], links.ids[id], lin[id]);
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
