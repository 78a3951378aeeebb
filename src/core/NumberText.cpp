#include "core/NumberText.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace grit
{

namespace
{
bool Digits(const std::string& s, std::size_t& i)
{
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9')
        ++i;
    return i > start;
}

bool Refuse(std::string* why, const std::string& reason)
{
    if (why) *why = reason;
    return false;
}

// A hex integer 0x...: its value, or false.
bool HexInteger(const std::string& s, std::size_t at, unsigned long long& v)
{
    if (s.size() <= at + 2 || s[at] != '0' || (s[at + 1] != 'x' && s[at + 1] != 'X')) return false;
    v = 0;
    for (std::size_t i = at + 2; i < s.size(); ++i)
    {
        const char c = s[i];
        const int d = c >= '0' && c <= '9'   ? c - '0'
                      : c >= 'a' && c <= 'f' ? c - 'a' + 10
                      : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                             : -1;
        if (d < 0 || v > (~0ULL >> 4)) return false;
        v = v * 16 + unsigned(d);
    }
    return true;
}

// Checks the forms every number shares; `at` is past the sign. False with a reason for the refused.
bool SharedForms(const std::string& s, std::size_t at, std::string* why)
{
    if (s.size() > at + 1 && s[at] == '0' && (s[at + 1] == 'o' || s[at + 1] == 'O'))
        return Refuse(why, "0o octal is read as text by YAML 1.1 readers (PyYAML); write it in decimal");
    if (s.size() > at + 1 && s[at] == '0' && s[at + 1] >= '0' && s[at + 1] <= '9')
        return Refuse(why, "a leading zero: YAML 1.2 reads 010 as 10, YAML 1.1 readers (PyYAML) as octal 8; "
                           "write it without the zero");
    if (s.size() > at && s[at] == '.' && s.size() > at + 1 && !(s[at + 1] >= '0' && s[at + 1] <= '9'))
        return Refuse(why, "infinity and NaN are not values a scene can hold");
    return true;
}
} // namespace

bool ParseNumberText(const std::string& s, Real& out, std::string* why)
{
    std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    if (!SharedForms(s, i, why)) return false;
    unsigned long long hex = 0;
    if (HexInteger(s, i, hex))
    {
        out = (s[0] == '-' ? -1.0 : 1.0) * Real(hex);
        return true;
    }
    if (s.size() > i + 1 && s[i] == '0' && (s[i + 1] == 'x' || s[i + 1] == 'X'))
        return Refuse(why, "C hex floats (0x1p-10) are not YAML numbers; write it in decimal");
    // [digits] [. [digits]] [e [sign] digits], with digits on at least one side of the point.
    const bool whole = Digits(s, i);
    bool fraction = false;
    if (i < s.size() && s[i] == '.')
    {
        ++i;
        fraction = Digits(s, i);
    }
    if (!whole && !fraction) return Refuse(why, "not a number");
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E'))
    {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (!Digits(s, i)) return Refuse(why, "an exponent needs digits");
    }
    if (i != s.size()) return Refuse(why, "not a number");
    errno = 0;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    if (errno == ERANGE && std::abs(out) > 1.0) return Refuse(why, "beyond the largest double, 1.8e308");
    if (errno == ERANGE || (out != 0 && std::abs(out) < std::numeric_limits<Real>::min()))
        return Refuse(why, "below the smallest normal double, 2.2e-308 (write 0 for zero)");
    return true;
}

bool ParseIntegerText(const std::string& s, long& out, std::string* why)
{
    std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    if (!SharedForms(s, i, why)) return false;
    unsigned long long hex = 0;
    if (HexInteger(s, i, hex))
    {
        if (hex > (unsigned long long)std::numeric_limits<long>::max()) return Refuse(why, "too large");
        out = (s[0] == '-' ? -1 : 1) * long(hex);
        return true;
    }
    if (!Digits(s, i) || i != s.size()) return Refuse(why, "not an integer");
    errno = 0;
    out = std::strtol(s.c_str(), nullptr, 10);
    if (errno == ERANGE) return Refuse(why, "too large");
    return true;
}

} // namespace grit
