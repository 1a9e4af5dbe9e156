//! The struct's name from the module's: `mass_spring_damper` becomes `MassSpringDamper`.

/// `snake_case` (or any mix) in UpperCamelCase; a leading digit (`_2dof`) keeps an
/// underscore before it so the result stays an identifier.
pub fn upper_camel(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    let mut upper = true;
    for c in name.chars() {
        if c == '_' {
            upper = true;
        } else if upper {
            if c.is_ascii_digit() && out.is_empty() {
                out.push('_');
            }
            out.extend(c.to_uppercase());
            upper = false;
        } else {
            out.push(c);
        }
    }
    if out.is_empty() {
        out.push_str("System");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::upper_camel;

    #[test]
    fn snake_case_becomes_upper_camel_case() {
        assert_eq!(upper_camel("mass_spring_damper"), "MassSpringDamper");
        assert_eq!(upper_camel("clock"), "Clock");
        assert_eq!(upper_camel("five_link_2d"), "FiveLink2d");
        assert_eq!(upper_camel("link_2"), "Link2");
        assert_eq!(upper_camel("_2dof"), "_2dof");
        assert_eq!(upper_camel("_"), "System");
    }
}
