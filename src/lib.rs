pub mod control;
pub mod description;
pub mod fmi2;
pub mod models;
pub mod physics;
