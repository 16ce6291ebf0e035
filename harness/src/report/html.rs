//! The report's HTML: one self-contained page (inline CSS, figures as inline SVG, no script and
//! no address to fetch at view time), built section by section.

use std::fmt::Write;

/// Escapes text for HTML element content and attribute values.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The page's style: readable on screen and in print, figures as wide as the text column.
const STYLE: &str = "\
body{font-family:system-ui,-apple-system,'Segoe UI',Roboto,sans-serif;margin:0;color:#1b1f24;background:#f6f7f9}
main{max-width:1180px;margin:0 auto;padding:24px 32px 64px;background:#fff}
h1{font-size:1.7em;margin:0.2em 0}h2{font-size:1.3em;margin-top:2em;border-bottom:2px solid #0072b2;padding-bottom:4px}
.lead{color:#444}nav ol{columns:2;padding-left:1.2em}nav a{color:#0072b2}
table{border-collapse:collapse;margin:0.8em 0;font-size:0.93em}
th,td{border:1px solid #d0d4da;padding:4px 10px;text-align:right;vertical-align:top}
th{background:#eef1f5}td.l,th.l{text-align:left}
figure{margin:1em 0}figure svg{width:100%;height:auto;display:block;border:1px solid #e1e4e8}
figcaption{color:#555;font-size:0.9em;margin-top:4px}
pre{background:#f3f4f6;padding:10px;overflow-x:auto;font-size:0.82em;line-height:1.35}
code{background:#f3f4f6;padding:1px 4px;font-size:0.9em}
.cmd{color:#555;font-size:0.88em}.warn{background:#fff4e0;border-left:4px solid #e69f00;padding:6px 10px;margin:6px 0}
.key{font-size:1.15em}.key b{font-size:1.3em}details{margin:0.6em 0}summary{cursor:pointer;color:#0072b2}
footer{margin-top:3em;color:#666;font-size:0.85em}
";

/// A table's markup (see [`Section::table`]).
fn table(headings: &[&str], rows: &[Vec<String>], left: &[usize]) -> String {
    let cell = |tag: &str, i: usize, v: &str| {
        let class = if left.contains(&i) {
            " class=\"l\""
        } else {
            ""
        };
        format!("<{tag}{class}>{}</{tag}>", escape(v))
    };
    let mut out = String::from("<table><thead><tr>");
    for (i, h) in headings.iter().enumerate() {
        out.push_str(&cell("th", i, h));
    }
    out.push_str("</tr></thead><tbody>\n");
    for row in rows {
        out.push_str("<tr>");
        for (i, v) in row.iter().enumerate() {
            out.push_str(&cell("td", i, v));
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody></table>\n");
    out
}

/// One section of the page: a heading with an anchor in the contents list, then its parts.
pub struct Section {
    id: String,
    heading: String,
    body: String,
}

impl Section {
    pub fn new(id: &str, heading: &str) -> Self {
        Section {
            id: id.into(),
            heading: heading.into(),
            body: String::new(),
        }
    }

    /// A paragraph of plain text.
    pub fn text(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p>{}</p>", escape(text));
    }

    /// A paragraph of markup the caller built from escaped parts.
    pub fn markup(&mut self, html: &str) {
        self.body.push_str(html);
        self.body.push('\n');
    }

    /// A table; the columns whose index is in `left` are left-aligned (text), the rest right
    /// (numbers).
    pub fn table(&mut self, headings: &[&str], rows: &[Vec<String>], left: &[usize]) {
        self.body.push_str(&table(headings, rows, left));
    }

    /// A two-column table of names (first column, as headings) and values, without a head row.
    pub fn facts(&mut self, rows: &[(String, String)]) {
        self.body.push_str("<table class=\"facts\"><tbody>\n");
        for (name, value) in rows {
            let _ = writeln!(
                self.body,
                "<tr><th class=\"l\">{}</th><td class=\"l\">{}</td></tr>",
                escape(name),
                escape(value)
            );
        }
        self.body.push_str("</tbody></table>\n");
    }

    /// A [`Section::table`] folded under `summary`.
    pub fn folded_table(
        &mut self,
        summary: &str,
        headings: &[&str],
        rows: &[Vec<String>],
        left: &[usize],
    ) {
        let _ = writeln!(
            self.body,
            "<details><summary>{}</summary>{}</details>",
            escape(summary),
            table(headings, rows, left)
        );
    }

    /// A figure: the SVG document inline (anything before its `<svg` element, an XML
    /// declaration, dropped) with a caption.
    pub fn figure(&mut self, svg: &str, caption: &str) {
        let svg = svg.find("<svg").map_or(svg, |i| &svg[i..]);
        let _ = writeln!(
            self.body,
            "<figure>{svg}<figcaption>{}</figcaption></figure>",
            escape(caption)
        );
    }

    /// Preformatted text (a command's own table), folded under `summary` unless `open`.
    pub fn pre(&mut self, summary: &str, text: &str, open: bool) {
        let _ = writeln!(
            self.body,
            "<details{}><summary>{}</summary><pre>{}</pre></details>",
            if open { " open" } else { "" },
            escape(summary),
            escape(text)
        );
    }

    /// The command line that gives the section's figures, for a reader to run it.
    pub fn command(&mut self, command: &str) {
        let _ = writeln!(
            self.body,
            "<p class=\"cmd\">from <code>{}</code></p>",
            escape(command)
        );
    }

    /// A warning the command printed.
    pub fn warning(&mut self, text: &str) {
        let _ = writeln!(self.body, "<p class=\"warn\">{}</p>", escape(text));
    }
}

/// The page: a title, a lead paragraph, the contents list, the sections in order, a footer.
pub struct Page {
    title: String,
    lead: String,
    sections: Vec<Section>,
    footer: String,
}

impl Page {
    pub fn new(title: &str, lead: &str) -> Self {
        Page {
            title: title.into(),
            lead: lead.into(),
            sections: Vec::new(),
            footer: String::new(),
        }
    }

    pub fn push(&mut self, section: Section) {
        self.sections.push(section);
    }

    pub fn footer(&mut self, text: &str) {
        self.footer = escape(text);
    }

    /// The finished document.
    pub fn finish(self) -> String {
        let mut out = String::new();
        let _ = write!(
            out,
            "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
             <title>{}</title><style>{STYLE}</style></head>\n<body><main>\n<h1>{}</h1>\n\
             <p class=\"lead\">{}</p>\n<nav><ol>",
            escape(&self.title),
            escape(&self.title),
            escape(&self.lead)
        );
        for s in &self.sections {
            let _ = write!(
                out,
                "<li><a href=\"#{}\">{}</a></li>",
                escape(&s.id),
                escape(&s.heading)
            );
        }
        out.push_str("</ol></nav>\n");
        for s in &self.sections {
            let _ = write!(
                out,
                "<section id=\"{}\"><h2>{}</h2>\n{}</section>\n",
                escape(&s.id),
                escape(&s.heading),
                s.body
            );
        }
        let _ = write!(
            out,
            "<footer>{}</footer>\n</main></body></html>\n",
            self.footer
        );
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_is_escaped_and_figures_lose_their_xml_declaration() {
        let mut p = Page::new("a <b> & c", "lead");
        let mut s = Section::new("s1", "One & two");
        s.text("x < y");
        s.figure(
            "<?xml version=\"1.0\"?>\n<svg viewBox=\"0 0 1 1\"></svg>",
            "cap \"q\"",
        );
        s.table(&["a", "b"], &[vec!["1".into(), "<2>".into()]], &[0]);
        p.push(s);
        let html = p.finish();
        assert!(html.contains("<title>a &lt;b&gt; &amp; c</title>"));
        assert!(html.contains("<a href=\"#s1\">One &amp; two</a>"));
        assert!(html.contains("<p>x &lt; y</p>"));
        assert!(!html.contains("<?xml"));
        assert!(html.contains("<figure><svg viewBox"));
        assert!(html.contains("cap &quot;q&quot;"));
        assert!(html.contains("<td class=\"l\">1</td><td>&lt;2&gt;</td>"));
    }
}
