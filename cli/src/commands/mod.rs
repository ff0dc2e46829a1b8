//! Handlers of the OpenSees commands, grouped as the OpenSees manual groups them.

pub mod analysis;
pub mod element;
pub mod envelope;
pub mod info;
pub mod load;
pub mod material;
pub mod model;
pub mod path_time;
pub mod query;
pub mod recorder;
pub mod table;
