//! `Wall9Params`: bad parameters are typed errors naming the model, and a wall built from
//! other parameters carries them (gravity equilibrium: the base reaction is the weight of
//! every floor).

use seisfe_kernel::NodeTag;
use seisfe_models::wall9::Wall9Params;
use seisfe_models::Error;

fn reason(e: Error) -> String {
    match e {
        Error::Invalid { model, reason } => {
            assert_eq!(model, "wall9");
            reason
        }
        other => panic!("expected Error::Invalid, got {other:?}"),
    }
}

#[test]
fn bad_parameters_are_typed_errors() {
    let cases = [
        (
            Wall9Params {
                stories: 0,
                ..Wall9Params::default()
            },
            "at least one story",
        ),
        (
            Wall9Params {
                length: 90.0,
                ..Wall9Params::default()
            },
            "boundary elements",
        ),
        (
            Wall9Params {
                floor_weight: -1.0,
                ..Wall9Params::default()
            },
            "floor weight",
        ),
        (
            Wall9Params {
                thickness: f64::NAN,
                ..Wall9Params::default()
            },
            "thickness",
        ),
    ];
    for (p, what) in cases {
        let r = reason(p.section().unwrap_err());
        assert!(r.contains(what), "{r}");
    }
    let p = Wall9Params::default();
    let sec = p.section().unwrap();
    assert!(reason(p.fixed_base(0, &sec).unwrap_err()).contains("element per story"));
}

#[test]
fn a_three_story_wall_carries_its_own_weight() {
    let p = Wall9Params {
        stories: 3,
        story_height: 120.0,
        length: 180.0,
        floor_weight: 100.0,
        ..Wall9Params::default()
    };
    let sec = p.section().unwrap();
    let (d, roof) = p.fixed_base(1, &sec).unwrap();
    assert_eq!(roof, NodeTag(4));
    assert_eq!(d.coords(roof).unwrap(), &[0.0, 360.0]);
    // gravity is held: the vertical base reaction balances the 3 floors of 100 kip
    let r = d.node_reaction(NodeTag(1), 1).unwrap();
    assert!((r.abs() - 300.0).abs() < 1e-6, "{r}");
    assert!(d.node_reaction(NodeTag(1), 0).unwrap().abs() < 1e-6);
}
