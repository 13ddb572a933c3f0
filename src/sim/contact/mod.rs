//! Contact laws, composed like LAMMPS GRANULAR: a normal unit (`normal`: linear spring–dashpot
//! or Hertz–Mindlin with Tsuji damping) that also supplies the tangential stiffness and
//! damping at the current overlap, a tangential unit with spring history and Coulomb cap
//! (`tangential`), and an optional rolling unit (`rolling`, Ai et al. 2011 type C).
//!
//! Cohesion (`cohesion`: SJKR in `cohesion_sjkr`, JKR in `cohesion_jkr`) wraps a composed
//! dry law as `Cohesive<L, C>` for the pairs of species its table switches on.
//!
//! A mixture of materials (`mixture`) replaces the composed law by `Mixture<N, ROLLING>`, one
//! composed law per pair of species looked up by the pair's species.
//!
//! `Composed<N, ROLLING>` is monomorphised: the kernel is compiled once per model and the
//! choice is made once per run (`ContactModel`), never inside the pair loop.

pub mod cohesion;
pub mod cohesion_jkr;
pub mod cohesion_sjkr;
pub mod composed;
pub mod lubricated_lanes;
pub mod lubricated_pair;
pub mod lubrication;
pub mod maxwell;
pub mod mixture;
pub mod normal;
pub mod pair;
pub mod rolling;
pub mod tangential;

use crate::sim::base::params::{CohesionModel, ContactParams, ElasticModel};
pub use cohesion::{CohesionLaw, Cohesive, PairTable};
pub use cohesion_jkr::Jkr;
pub use cohesion_sjkr::Sjkr;
pub use composed::Composed;
pub use mixture::Mixture;
pub use normal::{HertzMindlin, LinearSpringDashpot, NormalLaw, NormalResponse};
pub use pair::{ContactLaw, ContactResponse, EffectiveMass, PairKinematics};
pub use rolling::RollingResistance;
pub use tangential::CoulombSpring;

/// The law a run uses, chosen once from the parameters.
#[derive(Clone, Copy, Debug)]
pub enum ContactModel {
    Linear(Composed<LinearSpringDashpot, false>),
    LinearRolling(Composed<LinearSpringDashpot, true>),
    Hertz(Composed<HertzMindlin, false>),
    HertzRolling(Composed<HertzMindlin, true>),
    LinearSjkr(Cohesive<Composed<LinearSpringDashpot, false>, Sjkr>),
    LinearRollingSjkr(Cohesive<Composed<LinearSpringDashpot, true>, Sjkr>),
    HertzSjkr(Cohesive<Composed<HertzMindlin, false>, Sjkr>),
    HertzRollingSjkr(Cohesive<Composed<HertzMindlin, true>, Sjkr>),
    HertzJkr(Cohesive<Composed<HertzMindlin, false>, Jkr>),
    HertzRollingJkr(Cohesive<Composed<HertzMindlin, true>, Jkr>),
    LinearMix(Mixture<LinearSpringDashpot, false>),
    LinearRollingMix(Mixture<LinearSpringDashpot, true>),
    HertzMix(Mixture<HertzMindlin, false>),
    HertzRollingMix(Mixture<HertzMindlin, true>),
    LinearMixSjkr(Cohesive<Mixture<LinearSpringDashpot, false>, Sjkr>),
    LinearRollingMixSjkr(Cohesive<Mixture<LinearSpringDashpot, true>, Sjkr>),
    HertzMixSjkr(Cohesive<Mixture<HertzMindlin, false>, Sjkr>),
    HertzRollingMixSjkr(Cohesive<Mixture<HertzMindlin, true>, Sjkr>),
    HertzMixJkr(Cohesive<Mixture<HertzMindlin, false>, Jkr>),
    HertzRollingMixJkr(Cohesive<Mixture<HertzMindlin, true>, Jkr>),
}

/// The normal unit of a model (what the time step is derived from).
#[derive(Clone, Copy, Debug)]
pub enum NormalUnit<'a> {
    Linear(&'a LinearSpringDashpot),
    Hertz(&'a HertzMindlin),
}

/// A dry law, a cohesion unit and the Jkr unit's E*, turned into the model's variant.
trait IntoModel: ContactLaw {
    fn plain(self) -> ContactModel;
    fn sjkr(self, c: Cohesive<Self, Sjkr>) -> ContactModel;
    /// `None`: no JKR variant for this elastic model (linear).
    fn jkr(self, c: Cohesive<Self, Jkr>) -> Option<ContactModel>;
}

macro_rules! into_model {
    ($law:ty, $plain:ident, $sjkr:ident) => {
        into_model!(@impl $law, $plain, $sjkr, |_c| None);
    };
    ($law:ty, $plain:ident, $sjkr:ident, $jkr:ident) => {
        into_model!(@impl $law, $plain, $sjkr, |c| Some(ContactModel::$jkr(c)));
    };
    (@impl $law:ty, $plain:ident, $sjkr:ident, $jkr:expr) => {
        impl IntoModel for $law {
            fn plain(self) -> ContactModel {
                ContactModel::$plain(self)
            }
            fn sjkr(self, c: Cohesive<Self, Sjkr>) -> ContactModel {
                ContactModel::$sjkr(c)
            }
            #[allow(clippy::redundant_closure_call)]
            fn jkr(self, c: Cohesive<Self, Jkr>) -> Option<ContactModel> {
                ($jkr)(c)
            }
        }
    };
}
into_model!(Composed<LinearSpringDashpot, false>, Linear, LinearSjkr);
into_model!(Composed<LinearSpringDashpot, true>, LinearRolling, LinearRollingSjkr);
into_model!(Composed<HertzMindlin, false>, Hertz, HertzSjkr, HertzJkr);
into_model!(Composed<HertzMindlin, true>, HertzRolling, HertzRollingSjkr, HertzRollingJkr);
into_model!(Mixture<LinearSpringDashpot, false>, LinearMix, LinearMixSjkr);
into_model!(Mixture<LinearSpringDashpot, true>, LinearRollingMix, LinearRollingMixSjkr);
into_model!(Mixture<HertzMindlin, false>, HertzMix, HertzMixSjkr, HertzMixJkr);
into_model!(Mixture<HertzMindlin, true>, HertzRollingMix, HertzRollingMixSjkr, HertzRollingMixJkr);

/// The model of a dry law `dry` with the scene's cohesion (`e_star` for JKR).
fn with_cohesion<L: IntoModel>(
    dry: L,
    cohesion: Option<CohesionModel>,
    pairs: PairTable,
    e_star: f64,
) -> Result<ContactModel, String> {
    match cohesion {
        None => Ok(dry.plain()),
        Some(CohesionModel::Sjkr { energy_density }) => Ok(dry.sjkr(Cohesive {
            dry,
            cohesion: Sjkr { energy_density },
            pairs,
        })),
        Some(CohesionModel::Jkr { work_of_adhesion }) => dry
            .jkr(Cohesive {
                dry,
                cohesion: Jkr {
                    work_of_adhesion,
                    e_star,
                },
                pairs,
            })
            .ok_or_else(|| {
                "cohesion.model = \"jkr\" needs contact.model = \"hertz-mindlin\"".into()
            }),
    }
}

impl ContactModel {
    /// Derive every constant from the physical inputs (validated by the caller); refuses a
    /// cohesion model the elastic model cannot carry (JKR needs Hertz's E*, and one E* for
    /// every pair).
    pub fn new(p: &ContactParams) -> Result<ContactModel, String> {
        if let Some(c) = &p.cohesion {
            if let Some(e) = cohesion::check(c, &p.model) {
                return Err(e);
            }
        }
        let tangential = CoulombSpring {
            friction: p.friction,
        };
        let rolling = RollingResistance {
            friction: p.rolling_friction,
        };
        let roll = p.any_rolling();
        let pairs = match p.cohesion.as_ref().and_then(|c| c.pairs.as_ref()) {
            Some(list) => PairTable::from_pairs(list),
            None => PairTable::all(),
        };
        let cohesion = p.cohesion.as_ref().map(|c| c.model);
        let mix = p.species.as_ref();
        if let (Some(m), Some(CohesionModel::Jkr { .. })) = (mix, cohesion) {
            if m.materials.iter().any(|s| s.model != p.model) {
                return Err("cohesion.model = \"jkr\" needs one youngs_modulus and poisson_ratio for every species (the JKR unit takes one E*)".into());
            }
        }
        let e = p.restitution;
        match (&p.model, mix) {
            (
                ElasticModel::Linear {
                    kn,
                    tangential_ratio,
                    tangential_damping_ratio,
                },
                None,
            ) => {
                let normal =
                    LinearSpringDashpot::new(*kn, *tangential_ratio, *tangential_damping_ratio, e);
                let (plain, rolled) = both_variants(normal, tangential, rolling);
                match roll {
                    false => with_cohesion(plain, cohesion, pairs, f64::NAN),
                    true => with_cohesion(rolled, cohesion, pairs, f64::NAN),
                }
            }
            (
                ElasticModel::HertzMindlin {
                    youngs_modulus,
                    poisson_ratio,
                },
                None,
            ) => {
                let normal = HertzMindlin::new(*youngs_modulus, *poisson_ratio, e);
                let (plain, rolled) = both_variants(normal, tangential, rolling);
                match roll {
                    false => with_cohesion(plain, cohesion, pairs, normal.e_star),
                    true => with_cohesion(rolled, cohesion, pairs, normal.e_star),
                }
            }
            (ElasticModel::Linear { .. }, Some(m)) => {
                let unit = |a, b| mixture::linear_pair(&m.materials, a, b, e);
                match roll {
                    false => with_cohesion(
                        mixture::build::<_, false>(&m.materials, &m.pairs, unit),
                        cohesion,
                        pairs,
                        f64::NAN,
                    ),
                    true => with_cohesion(
                        mixture::build::<_, true>(&m.materials, &m.pairs, unit),
                        cohesion,
                        pairs,
                        f64::NAN,
                    ),
                }
            }
            (ElasticModel::HertzMindlin { .. }, Some(m)) => {
                let unit = |a, b| mixture::hertz_pair(&m.materials, a, b, e);
                let e_star = unit(0, 0).e_star;
                match roll {
                    false => with_cohesion(
                        mixture::build::<_, false>(&m.materials, &m.pairs, unit),
                        cohesion,
                        pairs,
                        e_star,
                    ),
                    true => with_cohesion(
                        mixture::build::<_, true>(&m.materials, &m.pairs, unit),
                        cohesion,
                        pairs,
                        e_star,
                    ),
                }
            }
        }
    }

    /// The normal unit of the dry part between species a and b (one unit unless a mixture).
    pub fn normal_unit(&self, a: u8, b: u8) -> NormalUnit<'_> {
        use ContactModel::*;
        match self {
            Linear(l) => NormalUnit::Linear(&l.normal),
            LinearRolling(l) => NormalUnit::Linear(&l.normal),
            LinearSjkr(l) => NormalUnit::Linear(&l.dry.normal),
            LinearRollingSjkr(l) => NormalUnit::Linear(&l.dry.normal),
            Hertz(l) => NormalUnit::Hertz(&l.normal),
            HertzRolling(l) => NormalUnit::Hertz(&l.normal),
            HertzSjkr(l) => NormalUnit::Hertz(&l.dry.normal),
            HertzRollingSjkr(l) => NormalUnit::Hertz(&l.dry.normal),
            HertzJkr(l) => NormalUnit::Hertz(&l.dry.normal),
            HertzRollingJkr(l) => NormalUnit::Hertz(&l.dry.normal),
            LinearMix(l) => NormalUnit::Linear(&l.pair(a, b).normal),
            LinearRollingMix(l) => NormalUnit::Linear(&l.pair(a, b).normal),
            HertzMix(l) => NormalUnit::Hertz(&l.pair(a, b).normal),
            HertzRollingMix(l) => NormalUnit::Hertz(&l.pair(a, b).normal),
            LinearMixSjkr(l) => NormalUnit::Linear(&l.dry.pair(a, b).normal),
            LinearRollingMixSjkr(l) => NormalUnit::Linear(&l.dry.pair(a, b).normal),
            HertzMixSjkr(l) => NormalUnit::Hertz(&l.dry.pair(a, b).normal),
            HertzRollingMixSjkr(l) => NormalUnit::Hertz(&l.dry.pair(a, b).normal),
            HertzMixJkr(l) => NormalUnit::Hertz(&l.dry.pair(a, b).normal),
            HertzRollingMixJkr(l) => NormalUnit::Hertz(&l.dry.pair(a, b).normal),
        }
    }
}

/// The same units composed without and with rolling resistance.
fn both_variants<N: NormalLaw>(
    normal: N,
    tangential: CoulombSpring,
    rolling: RollingResistance,
) -> (Composed<N, false>, Composed<N, true>) {
    (
        Composed {
            normal,
            tangential,
            rolling,
        },
        Composed {
            normal,
            tangential,
            rolling,
        },
    )
}

/// Call `$body` with `$law` bound to the concrete (monomorphised) law of `$model`.
#[macro_export]
macro_rules! with_contact_law {
    ($model:expr, $law:ident => $body:expr) => {
        match $model {
            $crate::sim::contact::ContactModel::Linear($law) => $body,
            $crate::sim::contact::ContactModel::LinearRolling($law) => $body,
            $crate::sim::contact::ContactModel::Hertz($law) => $body,
            $crate::sim::contact::ContactModel::HertzRolling($law) => $body,
            $crate::sim::contact::ContactModel::LinearSjkr($law) => $body,
            $crate::sim::contact::ContactModel::LinearRollingSjkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzSjkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzRollingSjkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzJkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzRollingJkr($law) => $body,
            $crate::sim::contact::ContactModel::LinearMix($law) => $body,
            $crate::sim::contact::ContactModel::LinearRollingMix($law) => $body,
            $crate::sim::contact::ContactModel::HertzMix($law) => $body,
            $crate::sim::contact::ContactModel::HertzRollingMix($law) => $body,
            $crate::sim::contact::ContactModel::LinearMixSjkr($law) => $body,
            $crate::sim::contact::ContactModel::LinearRollingMixSjkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzMixSjkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzRollingMixSjkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzMixJkr($law) => $body,
            $crate::sim::contact::ContactModel::HertzRollingMixJkr($law) => $body,
        }
    };
}
