//! The models this library exports as FMUs, one file each.
//! (Branch `physics` only adds the plant mapping; the `fmi2_export!` list
//! lives on branch `fmi` and gets `plant::CrashPlant` at the merge.)
pub mod plant;
