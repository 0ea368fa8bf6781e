// Vec3: a small, trivially copyable 3-vector for the DEM hot loops.
//
// Eigen's fixed-size vectors are fine for set-up code; the step loop uses this
// plain aggregate so that particle arrays are contiguous doubles with no
// alignment padding and every operation inlines.
#pragma once

#include <cmath>

namespace dem
{

struct Vec3
{
    double x, y, z;

    constexpr double operator[](int k) const
    {
        return k == 0 ? x : (k == 1 ? y : z);
    }
    double& operator[](int k) { return k == 0 ? x : (k == 1 ? y : z); }

    Vec3& operator+=(const Vec3& b) { x += b.x; y += b.y; z += b.z; return *this; }
    Vec3& operator-=(const Vec3& b) { x -= b.x; y -= b.y; z -= b.z; return *this; }
    Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b)
{
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr Vec3 operator-(const Vec3& a, const Vec3& b)
{
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
constexpr Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3& a)
{
    return {s*a.x, s*a.y, s*a.z};
}
constexpr Vec3 operator*(const Vec3& a, double s)
{
    return {s*a.x, s*a.y, s*a.z};
}
constexpr double dot(const Vec3& a, const Vec3& b)
{
    return a.x*b.x + a.y*b.y + a.z*b.z;
}
constexpr Vec3 cross(const Vec3& a, const Vec3& b)
{
    return {a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x};
}
constexpr double norm2(const Vec3& a) { return dot(a, a); }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

} // namespace dem
