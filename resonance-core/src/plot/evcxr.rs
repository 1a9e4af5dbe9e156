//! Inline display in a Rust Jupyter kernel (evcxr): a value shows itself when it has an
//! `evcxr_display` method that prints its content between `EVCXR_BEGIN_CONTENT <mime>`
//! and `EVCXR_END_CONTENT` lines. Pictures print PNG (base64), animations their HTML
//! player. The methods are the `evcxr` cargo feature; the text they print is made here.

use base64::Engine as _;

use crate::error::Result;

/// One evcxr content block.
fn block(mime: &str, content: &str) -> String {
    format!("EVCXR_BEGIN_CONTENT {mime}\n{content}\nEVCXR_END_CONTENT\n")
}

/// A PNG file as evcxr shows it, or the error that kept it from being drawn.
pub(crate) fn png(bytes: Result<Vec<u8>>) -> String {
    match bytes {
        Ok(png) => block(
            "image/png",
            &base64::engine::general_purpose::STANDARD.encode(png),
        ),
        Err(e) => block("text/plain", &e.to_string()),
    }
}

/// An HTML fragment as evcxr shows it, or the error that kept it from being made.
pub(crate) fn html(fragment: Result<String>) -> String {
    match fragment {
        Ok(html) => block("text/html", &html),
        Err(e) => block("text/plain", &e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    #[test]
    fn content_blocks_are_exact() {
        assert_eq!(
            png(Ok(vec![0x89, b'P', b'N', b'G'])),
            "EVCXR_BEGIN_CONTENT image/png\niVBORw==\nEVCXR_END_CONTENT\n"
        );
        assert_eq!(
            html(Ok("<b>hi</b>".to_string())),
            "EVCXR_BEGIN_CONTENT text/html\n<b>hi</b>\nEVCXR_END_CONTENT\n"
        );
        assert_eq!(
            png(Err(Error::NoTrajectory)),
            format!(
                "EVCXR_BEGIN_CONTENT text/plain\n{}\nEVCXR_END_CONTENT\n",
                Error::NoTrajectory
            )
        );
    }
}
