/*---------------------------------------------------------------------------*\
    fbald: ultrasonic-vibration-assisted fluidized-bed CFD-DEM
-------------------------------------------------------------------------------
License
    This file is part of fbald.

    fbald is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    fbald is distributed in the hope that it will be useful, but WITHOUT
    ANY WARRANTY; without even the implied warranty of MERCHANTABILITY or
    FITNESS FOR A PARTICULAR PURPOSE.  See the GNU General Public License
    for more details.

    You should have received a copy of the GNU General Public License
    along with fbald.  If not, see <http://www.gnu.org/licenses/>.

Class
    Foam::WallHertzMindlin

Group
    fbald cohesiveContact

Description
    Particle-wall Hertz-Mindlin contact (paper section 2.2: the wall is a
    body of infinite mass and radius, so m* = m_i and R* = R_i), with
    optional JKR wall cohesion (surfaceEnergy, default 0 as in the paper).
    The scalar law, damping, friction and rolling are those of
    PairHertzMindlinJKR (see JKRContactLaw.H), with its two conventions for
    a cohesive wall (entry convention, needed when surfaceEnergy > 0):
    edem attracts from EDEM's gap delta_c on one curve, with Hertz
    stiffnesses and the positive repulsive part of F_JKR as the friction
    load; hysteretic forms the contact on touching and carries tension
    until the JKR separation overlap, then drops the wall collision record.
    Without cohesion (the paper's walls) both are plain Hertz-Mindlin.

    The wall velocity is the wall's own motion, never the gas velocity at an
    inlet. The wall sites carry the boundary values of the field named by
    the entry U of pairCollisionCoeffs (default: the gas U):
    - when U names a wall-velocity field other than the gas velocity (the
      solver's Uwall: zero on fixed walls, the wall motion on vibrating
      ones), those values are the wall velocity on every wall;
    - when U is the gas velocity, the wall velocity is zero on every wall
      except the movingWalls, which take the gas value of the patch (on a
      no-slip moving wall, e.g. movingWallVelocity, that is the wall's
      velocity).

Usage
    In pairCollisionCoeffs of constant/kinematicCloudProperties:
    \verbatim
    wallModel   wallHertzMindlin;

    wallHertzMindlinCoeffs
    {
        youngsModulus       1e5;    // E of the wall [Pa], > 0
        poissonsRatio       0.3;    // nu of the wall, in (-1, 0.5)
        restitution         0.9;    // e, in (0, 1]
        frictionCoefficient 0.3;    // mu, >= 0
        rollingFriction     0.01;   // mu_r, >= 0
        surfaceEnergy       0;      // optional gamma of eq 11, default 0
        convention          edem;   // edem or hysteretic; needed when
                                    // surfaceEnergy > 0
        collisionResolutionSteps 12; // Hertz impact, > 0
        movingWalls         (vibratingWall);  // optional, default ()
    }
    \endverbatim
    The particle's E and nu are youngsModulus and poissonsRatio of the
    cloud's constantProperties.

SourceFiles
    WallHertzMindlin.C

\*---------------------------------------------------------------------------*/

#ifndef WallHertzMindlin_H
#define WallHertzMindlin_H

#include "WallModel.H"
#include "CartesianWallModel.H"
#include "JKRContactLaw.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class WallHertzMindlin Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class WallHertzMindlin
:
    public WallModel<CloudType>,
    public CartesianWallModel<CloudType>
{
    // Private data

        //- Equivalent moduli of particle and wall
        scalar Estar_;
        scalar Gstar_;

        //- Damping factor beta of the restitution
        scalar beta_;

        //- Sliding and rolling friction coefficients
        scalar mu_;
        scalar muR_;

        //- Wall surface energy gamma of eq 11
        scalar gamma_;

        //- JKR convention of a cohesive wall
        JKRContactLaw::convention convention_;

        //- Steps per Hertz impact for the sub-cycle count
        scalar collisionResolutionSteps_;

        //- Per patch: does the wall move (velocity from the gas patch)?
        boolList moving_;


    // Private Member Functions

        //- Evaluate one wall site for the parcel at x
        void evaluateSite
        (
            typename CloudType::parcelType& p,
            const point& x,
            const point& site,
            const WallSiteData<vector>& data
        ) const;


protected:

    // Protected Member Functions

        //- Velocity of the wall at a site
        virtual vector wallVelocity(const WallSiteData<vector>& data) const;


public:

    //- Runtime type information
    TypeName("wallHertzMindlin");


    // Constructors

        //- Construct from dictionary
        WallHertzMindlin(const dictionary& dict, CloudType& cloud);


    //- Destructor
    virtual ~WallHertzMindlin() = default;


    // Member Functions

        //- Search radius for wall sites: the radius, plus minus the
        //  release overlap (edem: delta_c; hysteretic: the separation
        //  overlap) when the wall is cohesive
        virtual scalar pREff(const typename CloudType::parcelType& p) const;

        //- The model sub-cycles the collision step
        virtual bool controlsTimestep() const
        {
            return true;
        }

        //- Sub-cycles for the Hertz impact on the wall
        virtual label nSubCycles() const;

        //- Evaluate the wall interaction of a parcel
        virtual void evaluateWall
        (
            typename CloudType::parcelType& p,
            const List<point>& flatSitePoints,
            const List<WallSiteData<vector>>& flatSiteData,
            const List<point>& sharpSitePoints,
            const List<WallSiteData<vector>>& sharpSiteData
        ) const;

        //- Calculate the wall interaction for a parcel whose Cartesian
        //  position x the caller has computed (binnedCollision)
        virtual void evaluateWall
        (
            typename CloudType::parcelType& p,
            const point& x,
            const List<point>& flatSitePoints,
            const List<WallSiteData<vector>>& flatSiteData,
            const List<point>& sharpSitePoints,
            const List<WallSiteData<vector>>& sharpSiteData
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "WallHertzMindlin.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
