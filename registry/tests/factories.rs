//! The registry's factories through a mock model: lookups by OpenSees name, replacement by
//! a downstream entry, and errors that name the command and the argument.

use seisfe_kernel::{NodeIdx, Section, UniaxialMaterial};
use seisfe_materials::Elastic;
use seisfe_registry::{
    Args, BuildContext, ElementNodes, Entry, Error, Integration, Registry, SectionDef, Transf,
};
use std::collections::BTreeMap;

/// Materials by tag and 1D nodes at the given coordinates.
#[derive(Default)]
struct Mock {
    materials: BTreeMap<u32, Box<dyn UniaxialMaterial>>,
}

impl BuildContext for Mock {
    fn ndm(&mut self, _: &str) -> Result<usize, Error> {
        Ok(1)
    }
    fn material(&mut self, tag: u32, command: &str) -> Result<Box<dyn UniaxialMaterial>, Error> {
        self.materials
            .get(&tag)
            .cloned()
            .ok_or_else(|| Error::input(command, format!("uniaxialMaterial {tag} is not defined")))
    }
    fn section(&mut self, tag: u32, command: &str) -> Result<Box<dyn Section>, Error> {
        Err(Error::input(
            command,
            format!("section {tag} is not defined"),
        ))
    }
    fn transf(&self, _: u32) -> Option<Transf> {
        None
    }
    fn integration(&self, _: u32) -> Option<Integration> {
        None
    }
    fn element_nodes(&mut self, _: u32, nodes: &[u32], _: &str) -> Result<ElementNodes, Error> {
        Ok(ElementNodes {
            idx: (0..nodes.len()).map(NodeIdx).collect(),
            coords: nodes.iter().map(|&t| vec![t as f64]).collect(),
            ndm: 1,
            ndf: 1,
        })
    }
}

fn args(command: &str, words: &str) -> Args {
    Args::new(
        command.to_owned(),
        words.split_whitespace().map(String::from).collect(),
    )
}

#[test]
fn steel02_is_looked_up_by_name_and_starts_at_e0() {
    let r = Registry::builtin();
    let entry = r.material("Steel02").expect("Steel02 registered");
    let m = (entry.build)(
        &mut Mock::default(),
        &mut args("uniaxialMaterial Steel02 1", "50 29000 0.01"),
    )
    .unwrap();
    assert_eq!(m.initial_tangent(), 29000.0);
    assert!(
        r.material("steel02").is_none(),
        "names are case-sensitive as in OpenSees"
    );
}

#[test]
fn parallel_stiffness_is_the_sum_of_its_prototypes() {
    let mut cx = Mock::default();
    cx.materials
        .insert(1, Box::new(Elastic::new(100.0).unwrap()));
    cx.materials
        .insert(2, Box::new(Elastic::new(250.0).unwrap()));
    let r = Registry::builtin();
    let m = (r.material("Parallel").unwrap().build)(
        &mut cx,
        &mut args("uniaxialMaterial Parallel 3", "1 2"),
    )
    .unwrap();
    assert_eq!(m.initial_tangent(), 350.0);
}

#[test]
fn errors_name_the_command_and_the_argument() {
    let r = Registry::builtin();
    let build = r.material("Steel02").unwrap().build;
    let e = build(
        &mut Mock::default(),
        &mut args("uniaxialMaterial Steel02 1", "50 29000"),
    )
    .err()
    .unwrap();
    assert_eq!(
        e.to_string(),
        "uniaxialMaterial Steel02 1: missing argument 'b'"
    );
    let e = build(
        &mut Mock::default(),
        &mut args("uniaxialMaterial Steel02 1", "50 x 0.01"),
    )
    .err()
    .unwrap();
    assert_eq!(
        e.to_string(),
        "uniaxialMaterial Steel02 1: 'E0' must be a finite number, got 'x'"
    );
    let zl = r.element("zeroLength").unwrap().build;
    let e = zl(
        &mut Mock::default(),
        &mut args("element zeroLength 4", "1 2 -mat 7 -dir 1"),
        4,
    )
    .err()
    .unwrap();
    assert_eq!(
        e.to_string(),
        "element zeroLength 4: uniaxialMaterial 7 is not defined"
    );
}

#[test]
fn a_downstream_entry_is_added_or_replaces_one_of_the_same_name() {
    let mut r = Registry::builtin();
    let n = r.materials().len();
    let stiff: Entry<seisfe_registry::MaterialFactory> = Entry {
        name: "Elastic",
        usage: "`E` doubled",
        not_yet: "",
        build: |_, a| Ok(Box::new(Elastic::new(2.0 * a.f64("E")?).unwrap())),
    };
    r.add_material(stiff);
    assert_eq!(r.materials().len(), n, "replaced, not added");
    let m =
        (r.material("Elastic").unwrap().build)(&mut Mock::default(), &mut args("m", "5")).unwrap();
    assert_eq!(m.initial_tangent(), 10.0);
    r.add_material(Entry {
        name: "Twice",
        ..stiff
    });
    assert_eq!(r.materials().len(), n + 1);
    assert_eq!(r.materials().last().unwrap().name, "Twice");
}

#[test]
fn a_fiber_section_opens_its_block() {
    let r = Registry::builtin();
    let def = (r.section("Fiber").unwrap().build)(
        &mut Mock::default(),
        &mut Args::new(
            "section Fiber 1",
            vec!["-GJ".into(), "2.5".into(), "fiber 0 0 1 1".into()],
        ),
    )
    .unwrap();
    match def {
        SectionDef::Fibers { gj, body } => {
            assert_eq!(gj, Some(2.5));
            assert_eq!(body, "fiber 0 0 1 1");
        }
        SectionDef::Built(_) => panic!("a fiber section is built from its block"),
    }
}
