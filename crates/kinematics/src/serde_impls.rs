//! Serde for the data whose job-file form is not its fields one to one (feature `serde`):
//! the PUMA 560 configuration, written as its names, as the thesis's k1, k2, k3 or as the
//! toolbox's three letters.

use std::fmt;

use serde::de::{self, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::ser::{SerializeStruct, Serializer};
use serde::{Deserialize, Serialize};

use crate::configuration::{Elbow, Puma560Configuration, Shoulder, Wrist};

/// The fields of a configuration table.
const FIELDS: &[&str] = &["shoulder", "elbow", "wrist", "k"];

impl Serialize for Puma560Configuration {
    /// As its names: `{ shoulder = "right", elbow = "up", wrist = "flip" }`.
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut s = serializer.serialize_struct("Puma560Configuration", 3)?;
        s.serialize_field("shoulder", &self.shoulder)?;
        s.serialize_field("elbow", &self.elbow)?;
        s.serialize_field("wrist", &self.wrist)?;
        s.end()
    }
}

impl<'de> Deserialize<'de> for Puma560Configuration {
    /// From any of
    /// - the three-letter code, `"ruf"` ([`Puma560Configuration::from_code`]);
    /// - the names, `{ shoulder = "right", elbow = "up", wrist = "no-flip" }`, each optional
    ///   (the default's where left out);
    /// - the thesis's parameters, `{ k = [-1, 1, -1] }` (not together with names).
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(ConfigurationVisitor)
    }
}

struct ConfigurationVisitor;

impl<'de> Visitor<'de> for ConfigurationVisitor {
    type Value = Puma560Configuration;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(
            "a configuration: a three-letter code such as \"ruf\", a table of shoulder, elbow and wrist, or k = [k1, k2, k3]",
        )
    }

    fn visit_str<E: de::Error>(self, code: &str) -> Result<Self::Value, E> {
        Puma560Configuration::from_code(code).map_err(E::custom)
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let mut shoulder: Option<Shoulder> = None;
        let mut elbow: Option<Elbow> = None;
        let mut wrist: Option<Wrist> = None;
        let mut k: Option<Puma560Configuration> = None;
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "shoulder" => set(&mut shoulder, map.next_value()?, "shoulder")?,
                "elbow" => set(&mut elbow, map.next_value()?, "elbow")?,
                "wrist" => set(&mut wrist, map.next_value()?, "wrist")?,
                "k" => set(&mut k, map.next_value::<KParameters>()?.0, "k")?,
                other => return Err(de::Error::unknown_field(other, FIELDS)),
            }
        }
        match k {
            Some(_) if shoulder.is_some() || elbow.is_some() || wrist.is_some() => {
                Err(de::Error::custom(
                    "give either k = [k1, k2, k3] or the names shoulder, elbow, wrist, not both",
                ))
            }
            Some(configuration) => Ok(configuration),
            None => {
                let default = Puma560Configuration::default();
                Ok(Puma560Configuration::new(
                    shoulder.unwrap_or(default.shoulder),
                    elbow.unwrap_or(default.elbow),
                    wrist.unwrap_or(default.wrist),
                ))
            }
        }
    }
}

/// Stores a field's value, refusing a second one.
fn set<T, E: de::Error>(slot: &mut Option<T>, value: T, name: &'static str) -> Result<(), E> {
    if slot.replace(value).is_some() {
        return Err(E::duplicate_field(name));
    }
    Ok(())
}

/// `k = [k1, k2, k3]`: exactly three integers, each ±1.
struct KParameters(Puma560Configuration);

impl<'de> Deserialize<'de> for KParameters {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Three;

        impl<'de> Visitor<'de> for Three {
            type Value = KParameters;

            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an array of 3 values")
            }

            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
                let mut k = [0_i32; 3];
                let mut given = 0;
                while let Some(value) = seq.next_element::<i32>()? {
                    if let Some(slot) = k.get_mut(given) {
                        *slot = value;
                    }
                    given += 1;
                }
                if given != 3 {
                    return Err(de::Error::invalid_length(given, &self));
                }
                Puma560Configuration::from_k(k[0], k[1], k[2])
                    .map(KParameters)
                    .map_err(de::Error::custom)
            }
        }

        deserializer.deserialize_seq(Three)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Facing, Puma560DhDimensions, Sir1Configuration};

    fn parse<T: for<'de> Deserialize<'de>>(json: &str) -> Result<T, String> {
        serde_json::from_str(json).map_err(|e| e.to_string())
    }

    #[test]
    fn a_configuration_reads_from_names_k_or_code() {
        let righty_up_flip = Puma560Configuration::new(Shoulder::Right, Elbow::Up, Wrist::Flip);
        assert_eq!(
            parse::<Puma560Configuration>(
                r#"{"shoulder": "right", "elbow": "up", "wrist": "flip"}"#
            ),
            Ok(righty_up_flip)
        );
        assert_eq!(parse(r#"{"k": [-1, 1, -1]}"#), Ok(righty_up_flip));
        assert_eq!(parse(r#""run""#), Ok(righty_up_flip));
        // Left out: the default's (righty, elbow up, no flip).
        assert_eq!(
            parse(r#"{"wrist": "flip"}"#),
            Ok(Puma560Configuration {
                wrist: Wrist::Flip,
                ..Puma560Configuration::default()
            })
        );
        for (json, message) in [
            (r#"{"k": [1, 1, 1], "elbow": "up"}"#, "not both"),
            (r#"{"k": [1, 2, 1]}"#, "k2 must be +1 or -1, got 2"),
            (r#"{"k": [1, 1, 1, 1]}"#, "invalid length 4"),
            (r#"{"elbo": "up"}"#, "unknown field `elbo`"),
            (r#"{"elbow": "sideways"}"#, "unknown variant `sideways`"),
            (r#""rux""#, "letters are l or r"),
        ] {
            let e = parse::<Puma560Configuration>(json).expect_err(json);
            assert!(e.contains(message), "{json}: {e}");
        }
    }

    #[test]
    fn plain_data_round_trips() {
        for c in Puma560Configuration::ALL {
            let json = serde_json::to_string(&c).expect("serializes");
            assert_eq!(parse::<Puma560Configuration>(&json), Ok(c));
        }
        let sir1 = Sir1Configuration::new(Facing::Back, Elbow::Down);
        assert_eq!(
            serde_json::to_string(&sir1).expect("serializes"),
            r#"{"facing":"back","elbow":"down"}"#
        );
        let dims = Puma560DhDimensions::CLASSIC;
        let json = serde_json::to_string(&dims).expect("serializes");
        assert_eq!(parse::<Puma560DhDimensions>(&json), Ok(dims));
        assert!(
            parse::<Puma560DhDimensions>(r#"{"d1": 0.6}"#)
                .expect_err("incomplete")
                .contains("missing field")
        );
    }
}
