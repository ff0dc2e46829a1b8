//! Uniaxial stress-strain laws (OpenSees `uniaxialMaterial` equivalents).

mod bouc_wen;
mod concrete01;
mod concrete02;
mod elastic;
mod elastic_bilin;
mod elastic_multilinear;
mod elastic_pp;
mod elastic_pp_gap;
mod ent;
mod parallel;
mod root;
mod steel01;
mod steel02;
mod viscous;

pub use bouc_wen::BoucWen;
pub use concrete01::Concrete01;
pub use concrete02::Concrete02;
pub use elastic::Elastic;
pub use elastic_bilin::ElasticBilin;
pub use elastic_multilinear::ElasticMultiLinear;
pub use elastic_pp::ElasticPP;
pub use elastic_pp_gap::ElasticPPGap;
pub use ent::ENT;
pub use parallel::Parallel;
pub use root::bracketed_newton;
pub use steel01::Steel01;
pub use steel02::Steel02;
pub use viscous::Viscous;
