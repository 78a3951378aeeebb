#include "BuiltinPlugins.h"

#include "contact/HertzMindlin.h"
#include "contact/HertzMindlinJkr.h"

namespace grit
{

namespace
{
// The checked-in table of built-in contact models.
const BuiltinEntry<ContactModel> kBuiltinContactModels[] = {
    {"hertz_mindlin", "Hertz-Mindlin (no slip), viscoelastic damping, standard rolling friction (Eqs. 1-11)",
     [](const PluginSettings& s) -> std::unique_ptr<ContactModel>
     { return std::make_unique<HertzMindlinModel>(HertzMindlinSettings::Parse(s)); }},
    {"hertz_mindlin_jkr", "Hertz-Mindlin with JKR cohesion (Eqs. 12-13)",
     [](const PluginSettings& s) -> std::unique_ptr<ContactModel>
     { return std::make_unique<HertzMindlinJkrModel>(HertzMindlinJkrSettings::Parse(s)); }},
};
} // namespace

void RegisterBuiltinPlugins(ContactModelRegistry& registry)
{
    RegisterTable(registry, kBuiltinContactModels);
}

ContactModelRegistry MakeBuiltinRegistry()
{
    ContactModelRegistry r;
    RegisterBuiltinPlugins(r);
    return r;
}

} // namespace grit
