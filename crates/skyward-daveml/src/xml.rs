//! Helpers over `roxmltree` shared by the readers: element iteration, attributes, number
//! lists, and the [`Location`] of a node for error messages.

use crate::error::{DaveError, Location, Problem};
use roxmltree::{Document, Node};

/// Parse `text` as XML (DTD allowed: every DAVE-ML file starts with a `DOCTYPE`; external DTDs
/// are never fetched).
pub(crate) fn parse<'i>(text: &'i str, file: &str) -> Result<Document<'i>, DaveError> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    Document::parse_with_options(text, options).map_err(|e| {
        let pos = e.pos();
        DaveError::Xml {
            file: file.to_string(),
            line: pos.row,
            col: pos.col,
            message: e.to_string(),
        }
    })
}

/// The document being read and its file name, to build located errors.
#[derive(Clone, Copy)]
pub(crate) struct Source<'a, 'i> {
    pub doc: &'a Document<'i>,
    pub file: &'a str,
}

impl<'a, 'i> Source<'a, 'i> {
    /// 1-based line of `node`'s start.
    pub fn line(&self, node: Node) -> u32 {
        self.doc.text_pos_at(node.range().start).row
    }

    /// The location of `node` (its start tag) for an error message.
    pub fn location(&self, node: Node) -> Location {
        let pos = self.doc.text_pos_at(node.range().start);
        Location {
            file: self.file.to_string(),
            line: pos.row,
            col: pos.col,
            element: node.tag_name().name().to_string(),
        }
    }

    /// An [`DaveError::Invalid`] at `node`.
    pub fn error(&self, node: Node, problem: Problem) -> DaveError {
        DaveError::Invalid {
            at: Box::new(self.location(node)),
            problem: Box::new(problem),
        }
    }

    /// A required attribute.
    pub fn attribute<'n>(
        &self,
        node: Node<'n, 'i>,
        attribute: &'static str,
    ) -> Result<&'n str, DaveError> {
        node.attribute(attribute)
            .ok_or_else(|| self.error(node, Problem::MissingAttribute { attribute }))
    }

    /// An optional attribute holding a finite number.
    pub fn number_attribute(
        &self,
        node: Node,
        attribute: &'static str,
    ) -> Result<Option<f64>, DaveError> {
        match node.attribute(attribute) {
            None => Ok(None),
            Some(text) => parse_number(text).map(Some).ok_or_else(|| {
                self.error(
                    node,
                    Problem::BadNumber {
                        text: text.to_string(),
                    },
                )
            }),
        }
    }

    /// The finite numbers in `node`'s text, separated by commas and/or white space (comments
    /// between them are skipped), as in `bpVals`, `dataTable` and `signalValue`.
    pub fn numbers(&self, node: Node) -> Result<Vec<f64>, DaveError> {
        let mut out = Vec::new();
        for text in node
            .children()
            .filter(|n| n.is_text())
            .filter_map(|n| n.text())
        {
            for token in text.split(|c: char| c == ',' || c.is_whitespace()) {
                if token.is_empty() {
                    continue;
                }
                let value = parse_number(token).ok_or_else(|| {
                    self.error(
                        node,
                        Problem::BadNumber {
                            text: token.to_string(),
                        },
                    )
                })?;
                out.push(value);
            }
        }
        Ok(out)
    }

    /// Exactly one finite number in `node`'s text.
    pub fn number(&self, node: Node) -> Result<f64, DaveError> {
        let text = text_of(node);
        parse_number(text.trim()).ok_or_else(|| {
            self.error(
                node,
                Problem::BadNumber {
                    text: text.trim().to_string(),
                },
            )
        })
    }

    /// The first child element named `name`.
    pub fn child<'n>(
        &self,
        node: Node<'n, 'i>,
        name: &'static str,
    ) -> Result<Node<'n, 'i>, DaveError> {
        child(node, name).ok_or_else(|| self.error(node, Problem::MissingElement { child: name }))
    }
}

/// The child elements of `node` (comments, text and processing instructions skipped).
pub(crate) fn elements<'n, 'i>(node: Node<'n, 'i>) -> impl Iterator<Item = Node<'n, 'i>> {
    node.children().filter(|n| n.is_element())
}

/// The first child element named `name`, if any.
pub(crate) fn child<'n, 'i>(node: Node<'n, 'i>, name: &str) -> Option<Node<'n, 'i>> {
    elements(node).find(|n| n.tag_name().name() == name)
}

/// All text directly inside `node`, concatenated (comments skipped).
pub(crate) fn text_of(node: Node) -> String {
    node.children()
        .filter(|n| n.is_text())
        .filter_map(|n| n.text())
        .collect()
}

/// A finite `f64` from `text` (Rust's float syntax, which covers every DAVE-ML number
/// style: `.099`, `-.5`, `30.`, `1.01E-8`); `None` for anything else, NaN and infinities
/// included.
pub(crate) fn parse_number(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_accept_every_style_in_the_nesc_files() {
        for (text, value) in [
            (".099", 0.099),
            ("-.5", -0.5),
            ("30.", 30.0),
            ("1.01E-8", 1.01e-8),
        ] {
            assert_eq!(parse_number(text), Some(value));
        }
        assert_eq!(parse_number("inf"), None);
        assert_eq!(parse_number("NaN"), None);
        assert_eq!(parse_number("1,0"), None);
    }

    #[test]
    fn number_lists_skip_comments_and_mixed_separators() {
        let doc = parse("<t> 1.0,2.0 <!-- c, 9 --> 3.0\n,4 </t>", "t.xml").unwrap();
        let src = Source {
            doc: &doc,
            file: "t.xml",
        };
        assert_eq!(
            src.numbers(doc.root_element()).unwrap(),
            vec![1.0, 2.0, 3.0, 4.0]
        );
    }
}
