#pragma once
// 2-D point-robot worlds: the paper's tunnels, the grow-shrink robustness environments, occupancy maps
// from images, and the OMPL R^2 problem for any of them.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <memory>
#include <string>
#include <vector>

#include "assets/Primitives.h"

namespace unbolt::assets {

/// A bounded planar world for a point robot.
class World2D {
public:
    virtual ~World2D() = default;
    /// True when the point is inside the bounds and not inside an obstacle.
    virtual bool isFree(const Vec2& p) const = 0;
    virtual Vec2 lower() const = 0;
    virtual Vec2 upper() const = 0;
    /// Longest step a straight motion may take unchecked without jumping over an obstacle.
    virtual double checkStep() const = 0;
    virtual std::string name() const = 0;
};

/// Convex polygonal obstacles in a box, with a start and a goal.
class Environment2D : public World2D {
public:
    std::string title;
    Vec2 bounds[2] = {Vec2(-50, -50), Vec2(50, 50)};
    std::vector<Polygon2> obstacles;  ///< convex, counter-clockwise; their boundary counts as free
    Vec2 start = Vec2::Zero();
    Vec2 goal = Vec2::Zero();
    /// A free piecewise linear path from start to goal, known by construction.
    std::vector<Vec2> referencePath;

    bool isFree(const Vec2& p) const override;
    Vec2 lower() const override { return bounds[0]; }
    Vec2 upper() const override { return bounds[1]; }
    /// A quarter of the thinnest obstacle's width.
    double checkStep() const override;
    std::string name() const override { return title; }
    /// True when the straight segment a-b is free, checked every checkStep().
    bool segmentFree(const Vec2& a, const Vec2& b) const;
};

/// The paper's tunnel experiment: the point robot at the origin between two horizontal bars (60 long,
/// 5 thick) whose facing sides are `width` apart (5, 10 or 15 units); goal at (40, 0), outside the
/// tunnel; bounds [-50, 50]^2.
Environment2D makeTunnel(double width);
/// The three tunnels, widths 5, 10, 15.
std::vector<Environment2D> paperTunnels();

/// Grow-shrink robustness environments (bounds [-50, 50]^2, start at the origin):
///  "slit": a closed 20 x 20 room around the start whose right wall has a 1 unit slit; goal outside.
///  "corner-pocket": the start at the bottom of a 2 unit wide, 20 deep pocket in a corner block.
///  "l-corridor": a 2 unit wide L-shaped corridor: 20 along +x, then 20 along +y to the open.
Environment2D makeRobustnessEnvironment(const std::string& name);
std::vector<Environment2D> robustnessEnvironments();

/// Occupancy grid from an image: pixels darker than 128 (of 255) are obstacles.
class OccupancyMap : public World2D {
public:
    /// Loads a PGM (P2 or P5, any maxval) or PNG (grey, grey+alpha, RGB or RGBA; 8 or 16 bit).
    /// `resolution`: scene units per pixel; `origin`: world position of the image's lower-left corner.
    /// Throws InputError when the file cannot be read or is not a supported image.
    static OccupancyMap load(const std::string& path, double resolution = 1.0, const Vec2& origin = Vec2::Zero());
    /// The same from the file's bytes; `where` names the source in errors. Maps above 2^28 pixels are refused.
    static OccupancyMap decode(const std::string& data, const std::string& where, double resolution = 1.0,
                               const Vec2& origin = Vec2::Zero());
    /// From raw grey values, row 0 at the top of the image.
    OccupancyMap(int width, int height, std::vector<unsigned char> grey, double resolution, const Vec2& origin,
                 std::string name = "map");

    int width() const { return width_; }
    int height() const { return height_; }
    double resolution() const { return resolution_; }
    /// Obstacle at pixel (column, row), row 0 at the top.
    bool occupiedPixel(int col, int row) const { return occupied_[static_cast<std::size_t>(row) * width_ + col]; }

    bool isFree(const Vec2& p) const override;
    Vec2 lower() const override { return origin_; }
    Vec2 upper() const override { return origin_ + resolution_ * Vec2(width_, height_); }
    /// Half a pixel.
    double checkStep() const override { return 0.5 * resolution_; }
    std::string name() const override { return name_; }

private:
    int width_ = 0, height_ = 0;
    std::vector<bool> occupied_;
    double resolution_ = 1.0;
    Vec2 origin_ = Vec2::Zero();
    std::string name_;
};

/// An OMPL problem for a point robot in a 2-D world.
struct Problem2D {
    std::shared_ptr<const World2D> world;
    ompl::base::SpaceInformationPtr si;
    ompl::base::ProblemDefinitionPtr pdef;
};

/// R^2 state space with the world's bounds, validity = world.isFree, motion checking every
/// world.checkStep(), start and goal (a goal state with `goalThreshold`, default 1% of the extent).
/// Throws InputError when start or goal is not free (e.g. a start on a dark pixel of a map).
Problem2D makeProblem2D(std::shared_ptr<const World2D> world, const Vec2& start, const Vec2& goal,
                        double goalThreshold = -1.0);
/// Same for an environment's own start and goal.
Problem2D makeProblem2D(const Environment2D& environment, double goalThreshold = -1.0);

}  // namespace unbolt::assets
