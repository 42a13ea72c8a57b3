//! The XDMF 2 sidecar of an HDF5 dump: a small XML file that tells ParaView (its "Xdmf
//! Reader", or VTK's `vtkXdmfReader`) how the HDF5 datasets form a time series of point
//! clouds, so that opening the `.xdmf` file shows every frame with its arrays.
//!
//! One temporal collection; per frame a uniform grid of `Polyvertex` cells (one per
//! particle), its `Time`, the `position` dataset as XYZ geometry and every other dataset as
//! a node-centred scalar or vector attribute. Frames without particles are left out (a
//! grid of no points is not valid XDMF).

use std::fmt::Write;

/// One dataset of a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Dataset {
    /// Its name in the frame's group.
    pub name: String,
    /// 1 (scalar) or 3 (vector).
    pub components: usize,
    /// 64-bit integers (else 64-bit floats).
    pub integer: bool,
}

/// One frame: where its datasets are.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameEntry {
    /// The HDF5 file, relative to the sidecar's folder.
    pub file: String,
    /// The frame's group in the file (`/steps/000000000100`).
    pub group: String,
    /// The step.
    pub step: i64,
    /// The simulated time.
    pub time: f64,
    /// Number of particles.
    pub rows: usize,
    /// Its datasets other than `position`.
    pub datasets: Vec<Dataset>,
}

/// The sidecar's text for `frames`, titled `title`.
pub fn render(title: &str, frames: &[FrameEntry]) -> String {
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n");
    out.push_str("<Xdmf Version=\"2.0\">\n <Domain>\n");
    let _ = writeln!(
        out,
        "  <Grid Name=\"{}\" GridType=\"Collection\" CollectionType=\"Temporal\">",
        escape(title)
    );
    for f in frames.iter().filter(|f| f.rows > 0) {
        let n = f.rows;
        let _ = writeln!(
            out,
            "   <Grid Name=\"step {}\" GridType=\"Uniform\">",
            f.step
        );
        let _ = writeln!(out, "    <Time Value=\"{:e}\"/>", f.time);
        let _ = writeln!(
            out,
            "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{n}\" NodesPerElement=\"1\"/>"
        );
        out.push_str("    <Geometry GeometryType=\"XYZ\">\n");
        item(&mut out, f, "position", 3, false);
        out.push_str("    </Geometry>\n");
        for d in &f.datasets {
            let kind = if d.components == 3 {
                "Vector"
            } else {
                "Scalar"
            };
            let _ = writeln!(
                out,
                "    <Attribute Name=\"{}\" AttributeType=\"{kind}\" Center=\"Node\">",
                escape(&d.name)
            );
            item(&mut out, f, &d.name, d.components, d.integer);
            out.push_str("    </Attribute>\n");
        }
        out.push_str("   </Grid>\n");
    }
    out.push_str("  </Grid>\n </Domain>\n</Xdmf>\n");
    out
}

/// A `DataItem` pointing at dataset `name` of frame `f`.
fn item(out: &mut String, f: &FrameEntry, name: &str, components: usize, integer: bool) {
    let dims = if components == 1 {
        f.rows.to_string()
    } else {
        format!("{} {components}", f.rows)
    };
    let number = if integer { "Int" } else { "Float" };
    let _ = writeln!(
        out,
        "     <DataItem Dimensions=\"{dims}\" NumberType=\"{number}\" Precision=\"8\" \
         Format=\"HDF\">{}:{}/{}</DataItem>",
        escape(&f.file),
        escape(&f.group),
        escape(name)
    );
}

/// XML-escapes text (names come from deck words).
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_without_particles_are_left_out_and_names_escaped() {
        let frame = |rows| FrameEntry {
            file: "d.h5".into(),
            group: "/steps/000000000010".into(),
            step: 10,
            time: 1e-4,
            rows,
            datasets: vec![Dataset {
                name: "a<b".into(),
                components: 1,
                integer: false,
            }],
        };
        let text = render("dump d", &[frame(0), frame(2)]);
        assert_eq!(text.matches("<Grid Name=\"step 10\"").count(), 1);
        assert!(text.contains("Dimensions=\"2 3\""));
        assert!(text.contains("d.h5:/steps/000000000010/a&lt;b</DataItem>"));
    }
}
