// The public API's error boundary: whatever the engine throws leaves it as grit::Error.
#pragma once

#include "grit/Types.h"

#include <exception>
#include <new>

namespace grit
{

/// Runs f, rethrowing grit::Error as it is and any other std::exception (GritError bad input,
/// NumericalFailure, WriteFailure, std::bad_alloc) as grit::Error with the same message.
template <typename F> auto Guard(F&& f) -> decltype(f())
{
    try
    {
        return f();
    }
    catch (const Error&)
    {
        throw;
    }
    catch (const std::bad_alloc&)
    {
        throw Error("grit: out of memory");
    }
    catch (const std::exception& e)
    {
        throw Error(e.what());
    }
}

} // namespace grit
