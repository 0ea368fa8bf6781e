// FlatJoint: the flat-joint contact of Potyondy (2012), "A flat-jointed
// bonded-particle material for hard rock", 46th US Rock Mechanics /
// Geomechanics Symposium, ARMA 12-501; Potyondy (2015), "The bonded-particle
// model as a tool for rock mechanics research and application", Geosystem
// Engineering 18:1-28, doi:10.1080/12269328.2014.998346.
//
// Two particles A, B meet at a face: a disc of radius R = lambda min(RA, RB)
// centred at the contact point, normal n (A -> B). The face is split into
// Nr x Na elements: Nr rings of equal width, each cut into Na equal sectors.
// Element e of ring i, sector j (ri = R i/Nr, ro = R (i+1)/Nr,
// da = 2 pi/Na):
//   A_e   = (da/2)(ro^2 - ri^2)                                     [m^2]
//   rho_e = (2/3)(ro^3 - ri^3)/(ro^2 - ri^2) sin(da/2)/(da/2)   (centroid)
//   alpha_e = (j + 1/2) da  from the face's axis t1 (carried with the
//   contact plane like a shear force), r_e = rho_e (cos a t1 + sin a t2)
// Each element acts at its centroid (a quadrature of the face: the bending
// stiffness sum_e kn A_e (r_e.s)^2 tends to kn pi R^4/4 as the face is
// refined: 1 x 3 gives 0.61 of it, 2 x 8 0.91, 4 x 16 0.98;
// tests/dem/testFlatJoint.cpp).
//
// Relative motion of B's face at r_e over dt, dTheta = (wB - wA) dt split
// into the twist dThn = dTheta.n and the bending dThs:
//   dUn_e = vn dt + (dThs x r_e).n           (> 0 opening)          [m]
//   dUs_e = vt dt + dThn (n x r_e)           (in the plane)         [m]
// Element state: the opening g_e from the stress-free state (a gapped
// element starts at the installation gap g0 > 0), the shear force Fs_e,
// bonded or not. Stiffness per area kn = Eb/(RA + RB), ks = kn/(kn/ks)
// [Pa/m], as the parallel bond's (Eq 6).
//   g_e += dUn_e,  Fs_e -= ks A_e dUs_e          (Fs_e carried with n)
//   bonded:   Fn_e = -kn A_e g_e                 (compression > 0)
//   unbonded: Fn_e = max(0, -kn A_e g_e),  |Fs_e| <= mu Fn_e  (Coulomb)
// A bonded element breaks, and is unbonded from then on, in tension when
//   sigma_e = -Fn_e/A_e >= sigma_c, else in shear when
//   tau_e = |Fs_e|/A_e >= c + (Fn_e/A_e) tan(phi)                   [Pa]
// (then the unbonded law applies in the same step). The face's force and
// moment on B, about the contact point:
//   F = sum_e (Fn_e n + Fs_e),  M = sum_e r_e x (Fn_e n + Fs_e)
// A face whose elements are all unbonded still carries compression, shear
// up to friction and, through its compressed elements, a moment: the
// rotational resistance that parallel bonds lose when they break.
#pragma once

#include "dem/Vec3.hpp"
#include "dem/models/ContactKinematics.hpp"
#include "dem/models/ParallelBond.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dem
{
namespace models
{

//- One element of a face of unit radius: area and centroid in the face's
//  frame (t1, t2); a face of radius R scales them by R^2 and R
struct FaceElement
{
    double area;   //!< [R^2]
    double x, y;   //!< centroid along t1, t2 [R]
};

//- The Nr x Na elements of a face of unit radius, ring by ring from the
//  centre, sectors counter-clockwise from t1. Throws std::invalid_argument
//  for Nr < 1 or Na < 3 (centroids on a line carry no bending).
inline std::vector<FaceElement> faceElements(int nRadial, int nAngular)
{
    if (nRadial < 1 || nAngular < 3)
    {
        throw std::invalid_argument
        (
            "dem::models::faceElements: a flat-joint face needs at least 1"
            " ring and 3 sectors, not " + std::to_string(nRadial) + " x "
          + std::to_string(nAngular)
        );
    }
    constexpr double pi = 3.14159265358979323846;
    const double da = 2.0*pi/nAngular;
    const double chord = std::sin(0.5*da)/(0.5*da);
    std::vector<FaceElement> e;
    e.reserve(std::size_t(nRadial)*std::size_t(nAngular));
    for (int i = 0; i < nRadial; ++i)
    {
        const double ri = double(i)/nRadial, ro = double(i + 1)/nRadial;
        const double area = 0.5*da*(ro*ro - ri*ri);
        const double rho =
            2.0/3.0*(ro*ro*ro - ri*ri*ri)/(ro*ro - ri*ri)*chord;
        for (int j = 0; j < nAngular; ++j)
        {
            const double a = (j + 0.5)*da;
            e.push_back(FaceElement{area, rho*std::cos(a), rho*std::sin(a)});
        }
    }
    return e;
}

//- A face's stiffness, strength and frame
struct FlatJointFace
{
    Vec3 t1;             //!< in-plane axis, carried with the contact plane
    double radius;       //!< R [m]
    double kn, ks;       //!< normal and shear stiffness per area [Pa/m]
    double sigmaC;       //!< tensile strength of a bonded element [Pa]
    double cohesion;     //!< c of a bonded element [Pa]
    double tanPhi;       //!< tan(phi) of a bonded element [-]
    double friction;     //!< mu of an unbonded element [-]
    //- 1 once no element is bonded while the face is still closed: an
    //  unbonded flat joint, kept (compression, friction, interlock) until
    //  every element has opened
    std::int32_t unbonded = 0;
    std::int32_t pad_ = 0;
};

//- One element's state
struct ElementState
{
    Vec3 fs;             //!< shear force on B [N]
    double gap;          //!< opening from the stress-free state [m]
    double fn;           //!< normal force, compression > 0 [N] (output)
    std::int32_t bonded; //!< 1 bonded, 0 unbonded
    std::int32_t pad_;
};

//- What one update did
struct FaceUpdate
{
    Vec3 force{0, 0, 0};    //!< on B [N]
    Vec3 moment{0, 0, 0};   //!< on B about the contact point [N m]
    int nBonded = 0;        //!< bonded elements after the update
    int nClosed = 0;        //!< elements with gap <= 0 after the update
};

//- An in-plane unit vector for a normal n (the face's initial t1)
inline Vec3 faceAxis(const Vec3& n)
{
    const Vec3 a = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 t = a - dot(a, n)*n;
    return (1.0/norm(t))*t;
}

//- Advance a face by one step: geometry e[0..nElements), states s, the
//  contact's kinematics k, dTheta = (wB - wA) dt. onBreak(element, mode)
//  is called for each element that breaks.
template<class OnBreak>
FaceUpdate updateFlatJoint
(
    FlatJointFace& face,
    const FaceElement* e,
    ElementState* s,
    int nElements,
    const ContactKinematics& k,
    const Vec3& dTheta,
    double dt,
    OnBreak&& onBreak
)
{
    // The face's frame follows the contact plane
    rotateWithContactPlane(face.t1, k.n, k.spin*dt);
    face.t1 = (1.0/norm(face.t1))*face.t1;
    const Vec3 t2 = cross(k.n, face.t1);

    const double dThn = dot(dTheta, k.n);
    const Vec3 dThs = dTheta - dThn*k.n;
    const double R = face.radius;
    const double R2 = R*R;

    FaceUpdate u;
    for (int q = 0; q < nElements; ++q)
    {
        ElementState& st = s[q];
        const double A = e[q].area*R2;
        const Vec3 r = (e[q].x*R)*face.t1 + (e[q].y*R)*t2;
        const double dUn = k.vn*dt + dot(cross(dThs, r), k.n);
        const Vec3 dUs = dt*k.vt + dThn*cross(k.n, r);

        st.gap += dUn;
        rotateWithContactPlane(st.fs, k.n, k.spin*dt);
        st.fs -= (face.ks*A)*dUs;

        if (st.bonded)
        {
            st.fn = -face.kn*A*st.gap;
            if (-st.fn/A >= face.sigmaC)
            {
                st.bonded = 0;
                onBreak(q, BreakMode::tension);
            }
            else if (norm(st.fs)/A >= face.cohesion + st.fn/A*face.tanPhi)
            {
                st.bonded = 0;
                onBreak(q, BreakMode::shear);
            }
        }
        if (!st.bonded)
        {
            st.fn = st.gap < 0.0 ? -face.kn*A*st.gap : 0.0;
            const double fsMax = face.friction*st.fn;
            const double fs2 = norm2(st.fs);
            if (fs2 > fsMax*fsMax)
            {
                st.fs *= fsMax > 0.0 ? fsMax/std::sqrt(fs2) : 0.0;
            }
        }
        u.nBonded += st.bonded;
        u.nClosed += st.gap <= 0.0;
        const Vec3 F = st.fn*k.n + st.fs;
        u.force += F;
        u.moment += cross(r, F);
    }
    return u;
}

} // namespace models
} // namespace dem
