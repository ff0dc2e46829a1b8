//! The built-in components: every element, uniaxial material and section seisfe provides
//! under its OpenSees name.

pub mod elements;
mod elements_more;
pub mod materials;
mod materials_hysteretic;
mod materials_more;
pub mod sections;

use crate::table::Registry;

impl Registry {
    /// Every built-in element, uniaxial material and section.
    pub fn builtin() -> Self {
        let mut r = Registry::empty();
        for e in elements::entries()
            .into_iter()
            .chain(elements_more::entries())
        {
            r.add_element(e);
        }
        for m in materials::entries()
            .into_iter()
            .chain(materials_hysteretic::entries())
        {
            r.add_material(m);
        }
        for s in sections::entries() {
            r.add_section(s);
        }
        r
    }
}
