// The knowledge base: every frame of every `*.yaml` file under a folder, linked by `is-a` and resolved
// (C3 linearisation, effective slots). Immutable once loaded: all methods are const, so one knowledge base
// can serve several runs (WorkingState), across threads too.
//
//   auto kb = apo::frames::KnowledgeBase::load("kb");        // throws apo::InputError on a bad file
//   const Frame& f = kb.frame("S-to-A");                       // throws on an unknown name
//   for (const Frame* p : f.linearisation()) ...
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/frames/diagnostic.hpp"
#include "engine/frames/frame.hpp"

namespace apo::frames {

class KnowledgeBase {
 public:
  KnowledgeBase();
  KnowledgeBase(KnowledgeBase&&) noexcept;
  KnowledgeBase& operator=(KnowledgeBase&&) noexcept;
  KnowledgeBase(const KnowledgeBase&) = delete;
  KnowledgeBase& operator=(const KnowledgeBase&) = delete;
  ~KnowledgeBase();

  /// Loads every `*.yaml` file under `dir` (recursively, in path order). Throws apo::InputError at the
  /// first error (YAML syntax, unknown key or facet, duplicate frame, unknown parent, is-a cycle,
  /// inconsistent hierarchy); the message says how many more there are.
  static KnowledgeBase load(const std::filesystem::path& dir);

  /// Same, but never throws for bad files: every problem is appended to `diagnostics` and the knowledge
  /// base holds what could be loaded (frames with a bad parent keep their other parents).
  static KnowledgeBase load(const std::filesystem::path& dir, std::vector<Diagnostic>& diagnostics);

  /// Builds a knowledge base from (file name, YAML text) pairs, collecting problems into `diagnostics`.
  static KnowledgeBase from_texts(const std::vector<std::pair<std::string, std::string>>& files,
                                  std::vector<Diagnostic>& diagnostics);

  /// From one YAML text; throws apo::InputError at the first error.
  static KnowledgeBase from_text(std::string_view yaml, const std::string& file = "<text>");

  /// The frame named `name`, or nullptr.
  const Frame* find(std::string_view name) const;
  /// The frame named `name`; throws apo::InputError ("unknown frame 'x'") when there is none.
  const Frame& frame(std::string_view name) const;
  /// The frame with id `id` (0 <= id < size()).
  const Frame& frame(FrameId id) const { return *frames_[id]; }
  /// Every frame, sorted by name.
  const std::vector<const Frame*>& frames() const { return sorted_; }
  std::size_t size() const { return frames_.size(); }
  /// The names of every frame, sorted (for suggestions).
  std::vector<std::string> names() const;
  /// The frames that are (transitively) is-a `ancestor`, without `ancestor` itself, sorted by name.
  std::vector<const Frame*> descendants(const Frame& ancestor) const;
  /// The files loaded, in load order.
  const std::vector<std::string>& files() const { return files_; }

  /// The id of slot name `name` (for the by-id reads of WorkingState and Frame::slot_index), or kNoSlot
  /// when no frame has a slot of that name.
  SlotId slot_id(std::string_view name) const { return symbols_->find(name); }
  /// The slot name with id `id`.
  const std::string& slot_name(SlotId id) const { return symbols_->name(id); }
  /// How many slot names have ids (0 <= id < slot_id_count()).
  std::size_t slot_id_count() const { return symbols_->size(); }
  /// How many `if-needed` and `if-added` facets the frames have (DemonCall::id is below it).
  std::size_t demon_call_count() const { return demon_calls_; }

 private:
  void link(std::vector<Diagnostic>& diagnostics);
  void intern_slot_names();
  // Gives `f` its parents, its linearisation `lin` and its effective slots.
  void inherit(Frame& f, const std::vector<FrameId>& parents, const std::vector<FrameId>& lin);
  std::vector<std::unique_ptr<Frame>> frames_;  // Indexed by FrameId.
  std::vector<const Frame*> sorted_;
  std::unordered_map<std::string_view, FrameId> by_name_;
  std::vector<std::string> files_;
  std::unique_ptr<SymbolTable> symbols_;  // Held by pointer: frames point at it across moves.
  std::size_t demon_calls_ = 0;
};

}  // namespace apo::frames
