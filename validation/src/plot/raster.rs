//! PNG from the SVG of a figure (resvg), with the DejaVu Sans that the layout was measured
//! with (the `dejavu` crate embeds it): the picture does not depend on the fonts installed.

use resvg::tiny_skia::{Pixmap, Transform};
use resvg::usvg::{fontdb, Options, Tree};
use std::sync::{Arc, OnceLock};

/// PNG pixels per display pixel of the SVG (the drawing's own resolution, see
/// [`super::S`]).
const SCALE: f32 = super::S as f32;

fn fonts() -> Arc<fontdb::Database> {
    static DB: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = fontdb::Database::new();
        db.load_font_data(dejavu::sans::regular().to_vec());
        db.load_font_data(dejavu::sans::bold().to_vec());
        db.set_sans_serif_family("DejaVu Sans");
        Arc::new(db)
    })
    .clone()
}

/// Renders SVG text to PNG bytes at `SCALE` pixels per display pixel.
pub fn png(svg: &str) -> Result<Vec<u8>, String> {
    let opts = Options {
        fontdb: fonts(),
        font_family: "DejaVu Sans".into(),
        ..Options::default()
    };
    let tree = Tree::from_str(svg, &opts).map_err(|e| format!("SVG not readable: {e}"))?;
    let size = tree
        .size()
        .to_int_size()
        .scale_by(SCALE)
        .ok_or("figure of zero size")?;
    let mut pixmap =
        Pixmap::new(size.width(), size.height()).ok_or("figure too large for a PNG")?;
    resvg::render(
        &tree,
        Transform::from_scale(SCALE, SCALE),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| format!("PNG encoding: {e}"))
}
