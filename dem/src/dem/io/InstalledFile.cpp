// The installed-assembly file (dem::writeInstalled, dem::readInstalled;
// Genesis.hpp): a serial installation world's state in io::writeState's
// layout, and the group /genesis with
//   key          the installKey of the parameters it was installed with
//                (a string attribute, "name value" lines)
//   <report's>   the stage 1-3 fields of its GenesisReport (double
//                attributes: nPacked, packingPorosity, ..., installSeconds)
// Written to a temporary file beside the target, flushed, fsync'ed and
// renamed over it, as writeState writes.
#include "dem/procedures/Genesis.hpp"
#include "dem/io/StateFile.hpp"
#include "dem/World.hpp"
#include "dem/io/Hdf5Files.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem
{

namespace
{

using io::detail::Handle;

[[noreturn]] void fail(const std::string& file, const std::string& what)
{
    throw io::StateFileError("installed-assembly file " + file + ": " + what);
}

//- The report's stage 1-3 fields, by name, as doubles both ways
struct Field
{
    const char* name;
    double (*get)(const GenesisReport&);
    void (*set)(GenesisReport&, double);
};

#define DEM_FIELD(f, T)                                                       \
    Field{#f, [](const GenesisReport& r) { return double(r.f); },            \
          [](GenesisReport& r, double v) { r.f = T(v); }}
#define DEM_WALL(k)                                                           \
    Field{"wallStress" #k,                                                   \
          [](const GenesisReport& r) { return r.wallStress[k]; },            \
          [](GenesisReport& r, double v) { r.wallStress[k] = v; }}

const std::vector<Field>& fields()
{
    static const std::vector<Field> f
    {
        DEM_FIELD(nPacked, std::size_t),
        DEM_FIELD(packingPorosity, double),
        DEM_FIELD(installedPorosity, double),
        DEM_WALL(0), DEM_WALL(1), DEM_WALL(2),
        DEM_WALL(3), DEM_WALL(4), DEM_WALL(5),
        DEM_FIELD(meanWallStress, double),
        DEM_FIELD(particleStress, double),
        DEM_FIELD(forceRatio, double),
        DEM_FIELD(installSteps, std::uint64_t),
        DEM_FIELD(installConverged, bool),
        DEM_FIELD(nFloatingInitial, std::size_t),
        DEM_FIELD(nFloating, std::size_t),
        DEM_FIELD(nGrown, std::size_t),
        DEM_FIELD(maxGrowth, double),
        DEM_FIELD(floaterRounds, int),
        DEM_FIELD(packSeconds, double),
        DEM_FIELD(installSeconds, double),
    };
    return f;
}

#undef DEM_FIELD
#undef DEM_WALL

//- The first "name value" line in which two keys differ, as
//  "name: a's value, b's value"
std::string firstDifference(const std::string& a, const std::string& b)
{
    std::istringstream sa(a), sb(b);
    std::string la, lb;
    while (true)
    {
        const bool ga = bool(std::getline(sa, la));
        const bool gb = bool(std::getline(sb, lb));
        if (!ga && !gb)
        {
            return "";
        }
        if (!ga || !gb || la != lb)
        {
            const std::string& l = ga ? la : lb;
            const std::string name = l.substr(0, l.find(' '));
            auto value = [&](bool got, const std::string& line)
            {
                if (!got || line.compare(0, name.size() + 1, name + " ") != 0)
                {
                    return std::string("(none)");
                }
                return line.substr(name.size() + 1);
            };
            return name + ": " + value(ga, la) + " in the file, "
                + value(gb, lb) + " now";
        }
    }
}

} // namespace


void writeInstalled
(
    const World& installed,
    const GenesisParameters& params,
    const GenesisReport& report,
    const std::string& path
)
{
    if (installed.decomposed())
    {
        throw std::invalid_argument
        (
            "dem::writeInstalled: " + path + ": a decomposed installation"
            " cannot be written (serial genesis only)"
        );
    }
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const std::string tmp = path + ".installing." + std::to_string(::getpid());
    try
    {
        io::writeState(installed, tmp);
        Handle file(H5Fopen(tmp.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
        if (!file.valid())
        {
            fail(tmp, "cannot open for writing");
        }
        Handle g
        (
            H5Gcreate2(file, "genesis", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Gclose
        );
        if (!g.valid())
        {
            fail(tmp, "/genesis: cannot create group");
        }
        const std::string key = installKey(params);
        {
            Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(type, key.size() + 1);
            Handle space(H5Screate(H5S_SCALAR), H5Sclose);
            Handle a
            (
                H5Acreate2(g, "key", type, space, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose
            );
            if (!a.valid() || H5Awrite(a, type, key.c_str()) < 0)
            {
                fail(tmp, "/genesis@key: cannot write attribute");
            }
        }
        for (const Field& f : fields())
        {
            const double v = f.get(report);
            Handle space(H5Screate(H5S_SCALAR), H5Sclose);
            Handle a
            (
                H5Acreate2
                (
                    g, f.name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                    H5P_DEFAULT
                ),
                H5Aclose
            );
            if (!a.valid() || H5Awrite(a, H5T_NATIVE_DOUBLE, &v) < 0)
            {
                fail(tmp, std::string("/genesis@") + f.name
                    + ": cannot write attribute");
            }
        }
        if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0)
        {
            fail(tmp, "flush failed");
        }
    }
    catch (...)
    {
        std::remove(tmp.c_str());
        throw;
    }
    if (!io::detail::renameInto(tmp, path))
    {
        fail(path, "cannot rename the temporary file into place");
    }
}


World readInstalled
(
    const std::string& path,
    const GenesisParameters& params,
    GenesisReport& report
)
{
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    std::string key;
    GenesisReport r;
    {
        Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
        if (!file.valid())
        {
            fail(path, "cannot open (missing, or not an HDF5 file)");
        }
        if (H5Lexists(file, "genesis", H5P_DEFAULT) <= 0)
        {
            fail(path, "/genesis: missing group (not written by"
                " writeInstalled: a sample state is not an installed"
                " assembly)");
        }
        Handle g(H5Gopen2(file, "genesis", H5P_DEFAULT), H5Gclose);
        if (!g.valid() || H5Aexists(g, "key") <= 0)
        {
            fail(path, "/genesis@key: missing attribute");
        }
        {
            Handle a(H5Aopen(g, "key", H5P_DEFAULT), H5Aclose);
            Handle type(H5Aget_type(a), H5Tclose);
            if (!a.valid() || !type.valid() || H5Tget_class(type) != H5T_STRING)
            {
                fail(path, "/genesis@key: not a string");
            }
            std::vector<char> buf(H5Tget_size(type) + 1, '\0');
            if (H5Aread(a, type, buf.data()) < 0)
            {
                fail(path, "/genesis@key: cannot read attribute");
            }
            key = buf.data();
        }
        for (const Field& f : fields())
        {
            const std::string where = std::string("/genesis@") + f.name;
            if (H5Aexists(g, f.name) <= 0)
            {
                fail(path, where + ": missing attribute");
            }
            Handle a(H5Aopen(g, f.name, H5P_DEFAULT), H5Aclose);
            double v = 0;
            if (!a.valid() || H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0)
            {
                fail(path, where + ": cannot read attribute");
            }
            f.set(r, v);
        }
    }
    const std::string diff = firstDifference(key, installKey(params));
    if (!diff.empty())
    {
        throw std::invalid_argument
        (
            "installed-assembly file " + path + " was installed with other"
            " parameters (" + diff + "): remove it to install again"
        );
    }

    // The installation's world: readState replaces its whole state
    World w(params.contact, params.bond, params.integration, params.seed);
    io::readState(w, path);
    report = r;
    report.installedRead = true;
    return w;
}

} // namespace dem
