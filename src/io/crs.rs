//! The coordinate reference system an input names: an EPSG code or a WKT definition.
//!
//! Readers report what the file says (a shapefile's `.prj`, a LAS file's CRS record, a
//! FlatGeobuf header, a GeoJSON `crs` member, a WKT `SRID=`) and never guess; a missing
//! CRS is `None` on the input.
//!
//! ```
//! use outliner::io::crs::Crs;
//! let utm = Crs::from_name("urn:ogc:def:crs:EPSG::3067").unwrap();
//! assert_eq!(utm, Crs::Epsg(3067));
//! assert_eq!(utm.is_geographic(), Some(false));
//! assert_eq!(Crs::Epsg(4326).is_geographic(), Some(true));
//! assert_eq!(Crs::Wkt("GEOGCS[\"WGS 84\", ...]".into()).is_geographic(), Some(true));
//! assert_eq!(Crs::Epsg(4326).to_string(), "EPSG:4326");
//! ```

use std::fmt;

/// A coordinate reference system, as an input named it.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Crs {
    /// An EPSG code, such as 4326 (WGS 84 longitude/latitude) or 3067 (ETRS-TM35FIN).
    Epsg(u32),
    /// A WKT definition (WKT 1 as in a `.prj`, or WKT 2), kept as written.
    Wkt(String),
}

/// EPSG codes of common geographic (longitude/latitude) systems: WGS 84 (2D, 3D), ETRS89,
/// NAD83, NAD27, GDA94, GDA2020, JGD2000, JGD2011, CGCS2000, SIRGAS 2000, and OGC's CRS84
/// spelled as an EPSG code by some writers.
const GEOGRAPHIC_EPSG: [u32; 13] = [
    4326, 4979, 4258, 4269, 4267, 4283, 7844, 4612, 6668, 4490, 4674, 4937, 4617,
];

impl Crs {
    /// Reads a CRS name as GeoJSON's legacy `crs` member, GDAL and PROJ write it:
    /// `EPSG:3067`, `urn:ogc:def:crs:EPSG::3067`, `urn:ogc:def:crs:OGC:1.3:CRS84` (WGS 84
    /// longitude/latitude, as EPSG 4326), or a WKT text; `None` for anything else.
    ///
    /// ```
    /// use outliner::io::crs::Crs;
    /// assert_eq!(Crs::from_name("EPSG:2056"), Some(Crs::Epsg(2056)));
    /// assert_eq!(Crs::from_name("urn:ogc:def:crs:OGC:1.3:CRS84"), Some(Crs::Epsg(4326)));
    /// assert_eq!(Crs::from_name("my local grid"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Crs> {
        let name = name.trim();
        let upper = name.to_ascii_uppercase();
        if upper.ends_with("CRS84") {
            return Some(Crs::Epsg(4326));
        }
        let code = upper
            .strip_prefix("EPSG:")
            .or_else(|| upper.strip_prefix("URN:OGC:DEF:CRS:EPSG:"))
            .map(|rest| rest.rsplit(':').next().unwrap_or(rest));
        if let Some(code) = code {
            return code.trim().parse().ok().map(Crs::Epsg);
        }
        let wkt_keyword = [
            "GEOGCS[", "PROJCS[", "GEOGCRS[", "PROJCRS[", "GEODCRS[", "COMPD",
        ];
        wkt_keyword
            .iter()
            .any(|k| upper.starts_with(k))
            .then(|| Crs::Wkt(name.to_owned()))
    }

    /// Whether coordinates in this CRS are longitude/latitude: `Some(true)` for the
    /// geographic EPSG codes listed above and for WKT that starts `GEOGCS`/`GEOGCRS`/
    /// `GEODCRS`, `Some(false)` for other EPSG codes and for projected WKT, `None` when it
    /// cannot tell (a compound or unknown WKT).
    ///
    /// ```
    /// use outliner::io::crs::Crs;
    /// assert_eq!(Crs::Wkt("PROJCS[\"ETRS89 / TM35FIN(E,N)\", ...]".into()).is_geographic(), Some(false));
    /// assert_eq!(Crs::Wkt("COMPD_CS[...]".into()).is_geographic(), None);
    /// ```
    pub fn is_geographic(&self) -> Option<bool> {
        match self {
            Crs::Epsg(code) => Some(GEOGRAPHIC_EPSG.contains(code)),
            Crs::Wkt(text) => {
                let upper = text.trim_start().to_ascii_uppercase();
                if ["GEOGCS", "GEOGCRS", "GEODCRS", "GEOGRAPHICCRS"]
                    .iter()
                    .any(|k| upper.starts_with(k))
                {
                    Some(true)
                } else if ["PROJCS", "PROJCRS", "PROJECTEDCRS"]
                    .iter()
                    .any(|k| upper.starts_with(k))
                {
                    Some(false)
                } else {
                    None
                }
            }
        }
    }

    /// The EPSG code, when the CRS is one (WKT definitions are not looked up).
    ///
    /// ```
    /// assert_eq!(outliner::io::crs::Crs::Epsg(3857).epsg(), Some(3857));
    /// ```
    pub fn epsg(&self) -> Option<u32> {
        match self {
            Crs::Epsg(code) => Some(*code),
            Crs::Wkt(_) => None,
        }
    }
}

/// An ESRI-style geographic CRS: name, datum, spheroid, semi-major axis, inverse flattening.
struct Datum {
    gcs: &'static str,
    datum: &'static str,
    spheroid: &'static str,
    inverse_flattening: &'static str,
}

const WGS84: Datum = Datum {
    gcs: "GCS_WGS_1984",
    datum: "D_WGS_1984",
    spheroid: "WGS_1984",
    inverse_flattening: "298.257223563",
};
const ETRS89: Datum = Datum {
    gcs: "GCS_ETRS_1989",
    datum: "D_ETRS_1989",
    spheroid: "GRS_1980",
    inverse_flattening: "298.257222101",
};
const NAD83: Datum = Datum {
    gcs: "GCS_North_American_1983",
    datum: "D_North_American_1983",
    spheroid: "GRS_1980",
    inverse_flattening: "298.257222101",
};

impl Datum {
    fn geogcs(&self) -> String {
        format!(
            "GEOGCS[\"{}\",DATUM[\"{}\",SPHEROID[\"{}\",6378137.0,{}]],PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]]",
            self.gcs, self.datum, self.spheroid, self.inverse_flattening
        )
    }

    /// A transverse Mercator PROJCS on this datum (metres, scale 0.9996, false easting
    /// 500 km, latitude of origin 0).
    fn transverse_mercator(
        &self,
        name: &str,
        central_meridian: i32,
        false_northing: u32,
    ) -> String {
        format!(
            "PROJCS[\"{name}\",{},PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"False_Easting\",500000.0],PARAMETER[\"False_Northing\",{false_northing}.0],PARAMETER[\"Central_Meridian\",{central_meridian}.0],PARAMETER[\"Scale_Factor\",0.9996],PARAMETER[\"Latitude_Of_Origin\",0.0],UNIT[\"Meter\",1.0]]",
            self.geogcs()
        )
    }
}

/// The central meridian of UTM zone `zone` (1–60), in degrees.
fn utm_meridian(zone: u32) -> i32 {
    6 * zone as i32 - 183
}

impl Crs {
    /// The WKT 1 text of a `.prj` (ESRI's dialect, which GDAL and QGIS read too): a WKT
    /// definition as it is; for EPSG codes, the ones written without a CRS database:
    /// 4326 (WGS 84), 4258 (ETRS89), 4269 (NAD83), 3857 (Web Mercator), the UTM zones on
    /// WGS 84 (32601–32660 north, 32701–32760 south), on ETRS89 (25828–25838) and on NAD83
    /// (26901–26923), and 3067 (ETRS-TM35FIN). `None` for other codes.
    ///
    /// ```
    /// use outliner::io::crs::Crs;
    /// let utm = Crs::Epsg(32633).to_wkt1().unwrap();
    /// assert!(utm.starts_with("PROJCS[\"WGS_1984_UTM_Zone_33N\""));
    /// assert!(utm.contains("PARAMETER[\"Central_Meridian\",15.0]"));
    /// assert_eq!(Crs::Epsg(2056).to_wkt1(), None);
    /// assert_eq!(Crs::Wkt("PROJCS[\"x\"]".into()).to_wkt1().as_deref(), Some("PROJCS[\"x\"]"));
    /// ```
    pub fn to_wkt1(&self) -> Option<String> {
        let code = match self {
            Crs::Wkt(text) => return Some(text.clone()),
            Crs::Epsg(code) => *code,
        };
        // UTM zone series: the code of zone 0, the datum, the name's prefix, the
        // hemisphere, the false northing, the zones.
        let utm = [
            (32600, &WGS84, "WGS_1984", 'N', 0, 1..=60),
            (32700, &WGS84, "WGS_1984", 'S', 10_000_000, 1..=60),
            (25800, &ETRS89, "ETRS_1989", 'N', 0, 28..=38),
            (26900, &NAD83, "NAD_1983", 'N', 0, 1..=23),
        ];
        for (base, datum, prefix, hemisphere, false_northing, zones) in utm {
            if let Some(zone) = code.checked_sub(base).filter(|z| zones.contains(z)) {
                let name = format!("{prefix}_UTM_Zone_{zone}{hemisphere}");
                return Some(datum.transverse_mercator(&name, utm_meridian(zone), false_northing));
            }
        }
        Some(match code {
            4326 => WGS84.geogcs(),
            4258 => ETRS89.geogcs(),
            4269 => NAD83.geogcs(),
            3857 => format!(
                "PROJCS[\"WGS_1984_Web_Mercator_Auxiliary_Sphere\",{},PROJECTION[\"Mercator_Auxiliary_Sphere\"],PARAMETER[\"False_Easting\",0.0],PARAMETER[\"False_Northing\",0.0],PARAMETER[\"Central_Meridian\",0.0],PARAMETER[\"Standard_Parallel_1\",0.0],PARAMETER[\"Auxiliary_Sphere_Type\",0.0],UNIT[\"Meter\",1.0]]",
                WGS84.geogcs()
            ),
            3067 => ETRS89.transverse_mercator("ETRS_1989_TM35FIN", 27, 0),
            _ => return None,
        })
    }
}

impl fmt::Display for Crs {
    /// `EPSG:3067`, or the WKT text.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Crs::Epsg(code) => write!(f, "EPSG:{code}"),
            Crs::Wkt(text) => f.write_str(text),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        assert_eq!(Crs::from_name(" epsg:3067 "), Some(Crs::Epsg(3067)));
        assert_eq!(
            Crs::from_name("urn:ogc:def:crs:EPSG:6.6:32633"),
            Some(Crs::Epsg(32633))
        );
        assert_eq!(Crs::from_name("EPSG:abc"), None);
        assert!(matches!(
            Crs::from_name("PROJCS[\"x\"]"),
            Some(Crs::Wkt(ref t)) if t == "PROJCS[\"x\"]"
        ));
    }

    #[test]
    fn prj_texts() {
        let south = Crs::Epsg(32760).to_wkt1().unwrap();
        assert!(south.contains("WGS_1984_UTM_Zone_60S"), "{south}");
        assert!(south.contains("PARAMETER[\"Central_Meridian\",177.0]"));
        assert!(south.contains("PARAMETER[\"False_Northing\",10000000.0]"));
        let one = Crs::Epsg(32601).to_wkt1().unwrap();
        assert!(one.contains("PARAMETER[\"Central_Meridian\",-177.0]"));
        assert!(
            Crs::Epsg(4326)
                .to_wkt1()
                .unwrap()
                .starts_with("GEOGCS[\"GCS_WGS_1984\"")
        );
        let fin = Crs::Epsg(3067).to_wkt1().unwrap();
        assert!(fin.contains("GRS_1980") && fin.contains("Central_Meridian\",27.0"));
        for code in [32600, 32661, 32700, 32761, 25827, 25839, 26900, 26924, 3006] {
            assert_eq!(Crs::Epsg(code).to_wkt1(), None, "{code}");
        }
        for text in [WGS84.geogcs(), Crs::Epsg(3857).to_wkt1().unwrap(), fin] {
            let opens = text.matches('[').count();
            assert_eq!(opens, text.matches(']').count(), "{text}");
        }
    }

    #[test]
    fn geographic_or_not() {
        assert_eq!(Crs::Epsg(4258).is_geographic(), Some(true));
        assert_eq!(Crs::Epsg(32633).is_geographic(), Some(false));
        assert_eq!(
            Crs::Wkt("  GEOGCRS[\"WGS 84\"]".into()).is_geographic(),
            Some(true)
        );
    }
}
