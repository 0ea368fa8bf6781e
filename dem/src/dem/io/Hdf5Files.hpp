// What the HDF5 writers of libdem share (StateFile.cpp, InstalledFile.cpp):
// an owning HDF5 identifier and the fsync of an atomic write. Internal:
// includes hdf5.h, so only libdem's sources include it.
#pragma once

#include <hdf5.h>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace dem
{
namespace io
{
namespace detail
{

//- Owns an HDF5 identifier
class Handle
{
public:
    Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    ~Handle() { if (id_ >= 0) { close_(id_); } }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    operator hid_t() const { return id_; }
    bool valid() const { return id_ >= 0; }
private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

//- fsync a file or directory (best effort: an atomic write's last steps)
inline void fsyncPath(const std::string& p)
{
    const int fd = ::open(p.c_str(), O_RDONLY);
    if (fd >= 0)
    {
        ::fsync(fd);
        ::close(fd);
    }
}

//- The directory of a path, with its trailing slash ("." for none)
inline std::string directoryOf(const std::string& p)
{
    const auto slash = p.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : p.substr(0, slash + 1);
}

//- The last steps of an atomic write: fsync the written temporary file,
//  rename it over path, fsync the directory. False (the temporary file
//  removed, path as it was) when the rename fails
inline bool renameInto(const std::string& tmp, const std::string& path)
{
    fsyncPath(tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
    {
        std::remove(tmp.c_str());
        return false;
    }
    fsyncPath(directoryOf(path));
    return true;
}

} // namespace detail
} // namespace io
} // namespace dem
