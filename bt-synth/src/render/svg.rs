//! A small SVG writer: elements as text with escaped attributes. Hand-written rather
//! than a crate: the pictures use six element kinds, and no dependency is needed for
//! that.

use std::fmt::Write;

/// An SVG document being written.
pub(super) struct Svg {
    body: String,
    width: f64,
    height: f64,
}

impl Svg {
    /// An empty picture of `width` x `height` pixels.
    pub(super) fn new(width: f64, height: f64) -> Svg {
        Svg {
            body: String::new(),
            width,
            height,
        }
    }

    /// Appends `<name attrs.../>`, or `<name attrs...>text</name>` with `text` escaped.
    pub(super) fn element(&mut self, name: &str, attrs: &[(&str, String)], text: Option<&str>) {
        let _ = write!(self.body, "<{name}");
        for (k, v) in attrs {
            let _ = write!(self.body, " {k}=\"{}\"", escape(v));
        }
        match text {
            Some(t) => {
                let _ = writeln!(self.body, ">{}</{name}>", escape(t));
            }
            None => self.body.push_str("/>\n"),
        }
    }

    /// Opens a group `<g attrs...>`; close it with [`Svg::end_group`].
    pub(super) fn group(&mut self, attrs: &[(&str, String)]) {
        self.body.push_str("<g");
        for (k, v) in attrs {
            let _ = write!(self.body, " {k}=\"{}\"", escape(v));
        }
        self.body.push_str(">\n");
    }

    /// Closes the innermost group.
    pub(super) fn end_group(&mut self) {
        self.body.push_str("</g>\n");
    }

    /// A rectangle.
    pub(super) fn rect(
        &mut self,
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        fill: &str,
        extra: &[(&str, String)],
    ) {
        let mut attrs = vec![
            ("x", num(x)),
            ("y", num(y)),
            ("width", num(w)),
            ("height", num(h)),
            ("fill", fill.to_string()),
        ];
        attrs.extend_from_slice(extra);
        self.element("rect", &attrs, None);
    }

    /// A text label centred at (`x`, `y`).
    pub(super) fn text(&mut self, x: f64, y: f64, size: f64, text: &str, extra: &[(&str, String)]) {
        let mut attrs = vec![
            ("x", num(x)),
            ("y", num(y)),
            ("font-size", num(size)),
            ("text-anchor", "middle".to_string()),
            ("dominant-baseline", "central".to_string()),
        ];
        attrs.extend_from_slice(extra);
        self.element("text", &attrs, Some(text));
    }

    /// The document.
    pub(super) fn finish(self) -> String {
        format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
             viewBox=\"0 0 {w} {h}\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n\
             <defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" \
             markerWidth=\"7\" markerHeight=\"7\" orient=\"auto-start-reverse\">\
             <path d=\"M 0 0 L 10 5 L 0 10 z\" fill=\"#333\"/></marker></defs>\n\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{}</svg>\n",
            self.body,
            w = num(self.width),
            h = num(self.height),
        )
    }
}

/// A coordinate with at most two decimals, so pictures are byte-stable and small.
pub(super) fn num(v: f64) -> String {
    let r = (v * 100.0).round() / 100.0;
    if r == r.trunc() {
        format!("{}", r as i64)
    } else {
        format!("{r}")
    }
}

pub(super) use super::xml_escape as escape;
