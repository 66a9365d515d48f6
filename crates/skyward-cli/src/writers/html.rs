//! A self-contained `index.html` for a directory of SVG figures.
//!
//! Each figure's SVG is embedded inline (the page works when mailed or opened alone), with
//! a caption, a one-paragraph explanation and a link to the SVG file. All text given by
//! the caller is HTML-escaped; the SVG content is embedded as is (minus any `<?xml …?>`
//! declaration or `<!DOCTYPE>`), since it comes from our own [`super::svg`] writer.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::output_error;
use crate::error::CliError;

/// One figure of the index: an SVG file in the index directory and its text.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// SVG file name, relative to the index directory (e.g. `descent_profile.svg`).
    pub file: String,
    /// Short caption shown as the figure heading.
    pub caption: String,
    /// One paragraph: what the figure shows and how to read it.
    pub explanation: String,
}

/// Write `dir/index.html` embedding every figure's SVG; returns the path written.
///
/// Errors: a figure file that cannot be read (named in the error), or the index itself
/// cannot be written.
pub fn write_index(
    dir: &Path,
    title: &str,
    intro: &str,
    figures: &[Figure],
) -> Result<PathBuf, CliError> {
    let mut html = String::new();
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title}</title>\n<style>\n\
         body {{ font-family: sans-serif; max-width: 1000px; margin: 2em auto; padding: 0 1em; \
         line-height: 1.45; color: #222; }}\n\
         figure {{ margin: 2.5em 0; }}\n\
         figure svg {{ max-width: 100%; height: auto; border: 1px solid #ddd; }}\n\
         figcaption {{ font-weight: bold; margin: 0.5em 0; }}\n\
         nav a {{ margin-right: 1em; }}\n\
         </style>\n</head>\n<body>\n<h1>{title}</h1>\n<p>{intro}</p>\n",
        title = escape(title),
        intro = escape(intro),
    );
    if figures.len() > 1 {
        html.push_str("<nav>");
        for (i, f) in figures.iter().enumerate() {
            let _ = write!(html, "<a href=\"#fig{}\">{}</a>", i + 1, escape(&f.caption));
        }
        html.push_str("</nav>\n");
    }
    for (i, f) in figures.iter().enumerate() {
        let svg_path = dir.join(&f.file);
        let svg = std::fs::read_to_string(&svg_path).map_err(|e| output_error(&svg_path, e))?;
        let _ = write!(
            html,
            "<figure id=\"fig{n}\">\n<figcaption>Figure {n}. {caption}</figcaption>\n{svg}\n\
             <p>{explanation}</p>\n<p><a href=\"{href}\">{file}</a></p>\n</figure>\n",
            n = i + 1,
            caption = escape(&f.caption),
            svg = strip_prolog(&svg).trim(),
            explanation = escape(&f.explanation),
            href = escape(&f.file),
            file = escape(&f.file),
        );
    }
    html.push_str("</body>\n</html>\n");
    let path = dir.join("index.html");
    std::fs::write(&path, html).map_err(|e| output_error(&path, e))?;
    Ok(path)
}

/// Escape `&`, `<`, `>`, `"` and `'` for HTML text and attribute values.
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

/// Drop a leading XML declaration and DOCTYPE, which are not allowed inside HTML.
fn strip_prolog(svg: &str) -> &str {
    let mut rest = svg.trim_start();
    for (open, close) in [("<?xml", "?>"), ("<!DOCTYPE", ">")] {
        if rest.starts_with(open) {
            if let Some(end) = rest.find(close) {
                rest = rest[end + close.len()..].trim_start();
            }
        }
    }
    rest
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writers::svg::{write_svg, LineChart, SeriesStyle};
    use crate::writers::test_dir;

    #[test]
    fn escapes_text() {
        assert_eq!(
            escape(r#"a < b & "c" > 'd'"#),
            "a &lt; b &amp; &quot;c&quot; &gt; &#39;d&#39;"
        );
    }

    #[test]
    fn index_embeds_svg_and_escapes_caller_text() {
        let dir = test_dir("html");
        let chart = LineChart::new("Mach vs altitude", "altitude (ft)", "mach").with_series(
            "cruise",
            vec![(0.0, 0.3), (35000.0, 0.8)],
            SeriesStyle::Solid { color: 0 },
        );
        write_svg(&chart, &dir.join("mach.svg")).unwrap();
        std::fs::write(
            dir.join("hand.svg"),
            "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>",
        )
        .unwrap();
        let figures = [
            Figure {
                file: "mach.svg".into(),
                caption: "Mach <cruise>".into(),
                explanation: "Mach rises & falls; \"constant CAS\" below the crossover.".into(),
            },
            Figure {
                file: "hand.svg".into(),
                caption: "Empty".into(),
                explanation: "<script>alert(1)</script>".into(),
            },
        ];
        let path = write_index(&dir, "Run <1> report", "Intro & scope.", &figures).unwrap();
        assert_eq!(path, dir.join("index.html"));
        let html = std::fs::read_to_string(&path).unwrap();
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains("<title>Run &lt;1&gt; report</title>"));
        assert!(html.contains("<p>Intro &amp; scope.</p>"));
        assert!(html.contains("Figure 1. Mach &lt;cruise&gt;"));
        assert!(html.contains("&quot;constant CAS&quot;"));
        assert!(html.contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
        assert!(!html.contains("<script>"));
        assert_eq!(html.matches("<svg").count(), 2, "both SVGs embedded");
        assert!(!html.contains("<?xml"));
        assert!(html.contains("Mach vs altitude"));
        assert!(html.contains("<a href=\"mach.svg\">mach.svg</a>"));
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn missing_figure_names_the_file() {
        let dir = test_dir("html-missing");
        let figures = [Figure {
            file: "nope.svg".into(),
            caption: String::new(),
            explanation: String::new(),
        }];
        let err = write_index(&dir, "t", "i", &figures).unwrap_err();
        assert!(err.to_string().contains("nope.svg"), "{err}");
        assert!(!dir.join("index.html").exists());
        std::fs::remove_dir_all(dir).unwrap();
    }
}
