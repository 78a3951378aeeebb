// Creating an HDF5 file makes its folder, and a path that cannot hold one is an input error.
#include "core/Error.h"
#include "io/H5.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace grit;

TEST_CASE("A created HDF5 file gets its folders; a file in their way is an error naming the path", "[io]")
{
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "grit-test-h5file";
    fs::remove_all(dir);
    const fs::path nested = dir / "a" / "b" / "result.h5";
    {
        h5::File f(nested.string(), h5::Mode::Create);
    }
    CHECK(fs::is_regular_file(nested));
    // A plain file where a folder should be: what `grit run -o FILE` meets.
    std::ofstream(dir / "plain") << "not a folder";
    const std::string blocked = (dir / "plain" / "result.h5").string();
    CHECK_THROWS_AS(h5::File(blocked, h5::Mode::Create), GritError);
    CHECK_THROWS_WITH(h5::File(blocked, h5::Mode::Create),
                      Catch::Contains("cannot create the folder") && Catch::Contains(blocked));
    fs::remove_all(dir);
}
