// The one explicit call that registers grit's built-in plugins (no static self-registration).
#pragma once

#include "granular/ContactModelRegistry.h"

namespace grit
{

/// Registers every built-in contact model from the table in BuiltinPlugins.cpp.
void RegisterBuiltinPlugins(ContactModelRegistry& registry);

/// A registry with the built-ins already registered.
ContactModelRegistry MakeBuiltinRegistry();

} // namespace grit
