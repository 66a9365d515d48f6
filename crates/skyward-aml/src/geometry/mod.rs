//! Geometry of the engagement: frames and path angles on top of skyward-core's rotations,
//! maneuver planes (NORPLN, ρ_s), the nearest discrete plane (GETRXN) and the relative
//! geometry of two aircraft (RELGN). Pure functions of plain vectors; SI units, NED earth
//! frame (spec aml-combat §2, §4.7, §4.17).

pub mod frames;
pub mod getrxn;
pub mod norpln;
pub mod relgn;

pub use frames::{angle_between_rad, wrap_half_open_pi, PathAngles};
pub use getrxn::{nearest_plane, plane_increment_rad, DiscretePlane};
pub use norpln::{
    plane_normal, plane_normal_from_direction, plane_roll_rad, plane_rotation_through,
};
pub use relgn::{relative_geometry, Kinematics, PreviousDeviation, RelativeGeometry, SideGeometry};
