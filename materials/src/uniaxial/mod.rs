//! Uniaxial stress-strain laws (OpenSees `uniaxialMaterial` equivalents).

mod bouc_wen;
mod committed;
mod concrete01;
mod concrete02;
mod concrete04;
mod elastic;
mod elastic_bilin;
mod elastic_multilinear;
mod elastic_pp;
mod elastic_pp_gap;
mod ent;
mod fatigue;
mod hysteretic;
mod imk_bilin;
mod init_strain;
mod min_max;
mod mod_imk;
mod multi_linear;
mod pinching4;
mod parallel;
mod reinforcing_steel;
mod root;
mod series;
mod steel01;
mod steel02;
mod steel_mpf;
mod viscous;

pub use bouc_wen::{
    BoucWen, OPENSEES_MAX_ITER as BOUC_WEN_MAX_ITER, OPENSEES_TOL as BOUC_WEN_TOL,
};
pub use committed::Committed;
pub use concrete01::Concrete01;
pub use concrete02::Concrete02;
pub use concrete04::Concrete04;
pub use elastic::Elastic;
pub use elastic_bilin::ElasticBilin;
pub use elastic_multilinear::ElasticMultiLinear;
pub use elastic_pp::ElasticPP;
pub use elastic_pp_gap::ElasticPPGap;
pub use ent::ENT;
pub use fatigue::Fatigue;
pub use hysteretic::Hysteretic;
pub use imk_bilin::IMKBilin;
pub use init_strain::InitStrainMaterial;
pub use min_max::MinMax;
pub use mod_imk::{ImkParameters, ModIMKPeakOriented};
pub use multi_linear::MultiLinear;
pub use parallel::Parallel;
pub use pinching4::{DamageLaw, Pinching4, Pinching4Damage, Pinching4Side};
pub use reinforcing_steel::{Buckling, ReinforcingSteel, ReinforcingSteelOptions};
pub use root::bracketed_newton;
pub use series::Series;
pub use steel01::Steel01;
pub use steel02::Steel02;
pub use steel_mpf::SteelMPF;
pub use viscous::Viscous;
