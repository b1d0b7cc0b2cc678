#include "engine/world/kb_models.hpp"

#include <filesystem>

namespace apo::world {

ModelResolver kb_model_resolver(const frames::KnowledgeBase& kb) {
  return [&kb](const std::string& name, const SourceLocation& where) {
    const frames::Frame* frame = kb.find(name);
    if (frame == nullptr) {
      throw InputError(where, "unknown model '" + name + "': the knowledge base has no frame of that name");
    }
    const frames::EffectiveSlot* mesh = frame->slot("mesh");
    const frames::SlotDefinition* definition =
        mesh ? (mesh->value ? mesh->value : mesh->default_value) : nullptr;
    const std::optional<frames::Located<frames::Value>>& located =
        definition ? (mesh->value ? definition->value : definition->default_value) : std::nullopt;
    if (!located || !located->value.is_string()) {
      throw InputError(where,
                       "model '" + name + "' is not an object frame: it has no mesh slot naming a file");
    }
    ObjectModel model;
    const std::filesystem::path frame_file(located->where.file);
    model.mesh = frame_file.parent_path() / located->value.get<std::string>();
    std::error_code error;
    if (!std::filesystem::is_regular_file(model.mesh, error)) {
      throw InputError(located->where, "mesh file '" + located->value.get<std::string>() + "' of model " +
                                           name + " not found (" + model.mesh.string() + ")");
    }
    if (const frames::Value* scale = frame->static_value("scale"); scale && scale->is_number()) {
      model.scale = scale->get<double>();
    }
    if (const frames::Value* grasps = frame->static_value("grasps"); grasps && grasps->is_array()) {
      model.grasps = *grasps;
      const frames::EffectiveSlot* slot = frame->slot("grasps");
      const frames::SlotDefinition* written = slot->value ? slot->value : slot->default_value;
      const auto& value = slot->value ? written->value : written->default_value;
      if (value) model.grasps_where = value->where;
    }
    return model;
  };
}

}  // namespace apo::world
