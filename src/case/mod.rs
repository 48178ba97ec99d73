//! Case and result files: the JSON contract shared by the command line, the web page and
//! share links. Parsing and range checks are here; the physics never sees JSON.
//!
//! Layer rule: `case` uses no engine module except `section::mean_line` (validation
//! accepts exactly the mean-line names the section model reads) and the names of the
//! rotor's prescribed wake shapes (`wake::model::rotor_wake_shape_names`,
//! `DEFAULT_ROTOR_WAKE_SHAPE`: it accepts exactly the shapes the driver builds); the run
//! driver (`driver`) turns a case into engine inputs.

pub mod apc_file;
pub mod catalog;
pub mod measured;
pub mod polar_file;
pub mod polars;
pub mod presets;
pub mod result;
pub mod schema;
pub mod sweep;
pub mod validate;

pub use schema::*;
