//! Mutations for the fuzzing loop: byte-level ones for every target, and structure-aware
//! ones per format, so that mutants get past the first check of a reader: JSON trees
//! (GeoJSON, glTF with its data-URI buffers, GLB chunks with their lengths), WKT tokens,
//! text and OBJ lines, PNG chunks with their CRCs, freshly encoded images, SVG path data,
//! LAS files (written, then their header fields changed) and shapefile headers.

use serde_json::Value;

/// xorshift64*: small, seeded, reproducible.
pub struct Rng(pub u64);

impl Rng {
    /// The next 64 random bits.
    pub fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// A number in `0..n` (0 when `n` is 0).
    pub fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    /// A number below `rare` one time in `one_in`, else below `usual`.
    fn below_rarely(&mut self, one_in: usize, rare: usize, usual: usize) -> usize {
        let n = if self.chance(one_in) { rare } else { usual };
        self.below(n)
    }

    fn chance(&mut self, one_in: usize) -> bool {
        self.below(one_in) == 0
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Numbers at the edges, as text.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "2",
    "0.5",
    "3",
    "7",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "5e-324",
    "1e-320",
    "1e-300",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "9007199254740993",
    "1e15",
    "0.1",
    "1.0000000000000002",
    "123456789012345678901234567890",
    "0x10",
    "1,5",
    "--1",
    "1e",
    ".",
];

/// Tokens worth inserting as bytes: structure of every format.
const TOKENS: &[&[u8]] = &[
    b"\n",
    b",",
    b" ",
    b"\t",
    b"#",
    b"[",
    b"]",
    b"{",
    b"}",
    b"\"",
    b":",
    b"null",
    b"(",
    b")",
    b"\"type\":",
    b"\"coordinates\":",
    b"\"Feature\"",
    b"\"FeatureCollection\"",
    b"v ",
    b"f ",
    b"p ",
    b"l ",
    b"o ",
    b"/",
    b"\\\n",
    b"\"count\":",
    b"\"byteLength\":",
    b"\"uri\":",
    b"%2E%2E%2F",
    b"\"children\":",
    b"\"sparse\":",
    b"\"matrix\":",
    b"M",
    b"L",
    b"C",
    b"Q",
    b"A",
    b"Z",
    b"<path d=\"",
    b"\"/>",
    b"IHDR",
    b"IDAT",
    b"\xff\xd8\xff",
    b"\x00\x00\x00\x00",
    b"EMPTY",
    b"POINT",
    b"SRID=4326;",
    b"\r\n",
    b"\xef\xbb\xbf",
    b"\xc3\x28",
    b"\x00",
];

/// One mutant of `input` for `target`, `corpus` holding the target's other entries.
pub fn mutate(target: &str, input: &[u8], corpus: &[Vec<u8>], rng: &mut Rng) -> Vec<u8> {
    let structured = if rng.chance(3) {
        None
    } else {
        match target {
            "geojson" => json_mutant(input, corpus, rng, GEOJSON_WORDS),
            "gltf" => gltf_mutant(input, corpus, rng),
            "wkt" => Some(wkt_mutant(input, corpus, rng)),
            "text" => Some(text_mutant(input, rng)),
            "obj" => Some(obj_mutant(input, rng)),
            "image" => image_mutant(input, rng),
            "svg" => Some(svg_mutant(input, rng)),
            "las" => las_mutant(input, rng),
            "shapefile" => Some(shapefile_mutant(input, rng)),
            _ => None,
        }
    };
    let mut out = structured.unwrap_or_else(|| bytes_mutant(input, corpus, rng));
    out.truncate(1 << 20);
    out
}

/// Flips, replaces, inserts, deletes, duplicates and splices bytes.
pub fn bytes_mutant(input: &[u8], corpus: &[Vec<u8>], rng: &mut Rng) -> Vec<u8> {
    let mut out = input.to_vec();
    for _ in 0..1 + rng.below(4) {
        let n = out.len();
        match rng.below(8) {
            0 if n > 0 => {
                let i = rng.below(n);
                out[i] ^= 1 << rng.below(8);
            }
            1 if n > 0 => {
                let i = rng.below(n);
                out[i] = *rng.pick(&[0u8, 0xff, b'\n', b'-', b'9', b'.', b'e', b'0']);
            }
            2 => {
                let token = *rng.pick(TOKENS);
                let at = rng.below(n + 1);
                out.splice(at..at, token.iter().copied());
            }
            3 if n > 0 => {
                let from = rng.below(n);
                let to = (from + 1 + rng.below(64)).min(n);
                out.drain(from..to);
            }
            4 if n > 0 => {
                let from = rng.below(n);
                let to = (from + 1 + rng.below(256)).min(n);
                let piece = out[from..to].to_vec();
                let at = rng.below(n + 1);
                out.splice(at..at, piece);
            }
            5 if !corpus.is_empty() => {
                let other = &corpus[rng.below(corpus.len())];
                if !other.is_empty() {
                    let from = rng.below(other.len());
                    let to = (from + 1 + rng.below(512)).min(other.len());
                    let at = rng.below(n + 1);
                    out.splice(at..at, other[from..to].iter().copied());
                }
            }
            6 => {
                let number = rng.pick(NUMBERS).as_bytes();
                let at = rng.below(n + 1);
                out.splice(at..at, number.iter().copied());
            }
            _ => {
                let at = rng.below(n + 1);
                let byte = rng.next() as u8;
                out.insert(at, byte);
            }
        }
    }
    out
}

// ---- JSON trees: GeoJSON and glTF ------------------------------------------------------

const GEOJSON_WORDS: &[&str] = &[
    "type",
    "coordinates",
    "features",
    "geometry",
    "geometries",
    "properties",
    "bbox",
    "crs",
    "name",
    "id",
    "Feature",
    "FeatureCollection",
    "Point",
    "MultiPoint",
    "LineString",
    "MultiLineString",
    "Polygon",
    "MultiPolygon",
    "GeometryCollection",
    "urn:ogc:def:crs:EPSG::3067",
    "EPSG:4326",
];

const GLTF_WORDS: &[&str] = &[
    "accessors",
    "bufferViews",
    "buffers",
    "buffer",
    "bufferView",
    "byteOffset",
    "byteStride",
    "byteLength",
    "count",
    "componentType",
    "type",
    "sparse",
    "indices",
    "values",
    "nodes",
    "children",
    "mesh",
    "meshes",
    "primitives",
    "attributes",
    "POSITION",
    "mode",
    "matrix",
    "translation",
    "rotation",
    "scale",
    "scene",
    "scenes",
    "uri",
    "normalized",
    "min",
    "max",
    "VEC3",
    "VEC2",
    "SCALAR",
    "MAT4",
    "../secret.bin",
    "%2E%2E/x.bin",
    "/dev/zero",
    "file:///etc/hostname",
    "data:application/octet-stream;base64,AAAA",
    "data:,",
];

/// Parses `input` as JSON and changes its tree; `None` when it is not JSON.
fn json_mutant(input: &[u8], corpus: &[Vec<u8>], rng: &mut Rng, words: &[&str]) -> Option<Vec<u8>> {
    let mut tree: Value = serde_json::from_slice(input).ok()?;
    let donors: Vec<Value> = corpus
        .iter()
        .filter_map(|c| serde_json::from_slice(c).ok())
        .collect();
    for _ in 0..1 + rng.below(3) {
        mutate_tree(&mut tree, &donors, rng, words);
    }
    Some(if rng.chance(2) {
        serde_json::to_vec(&tree).ok()?
    } else {
        serde_json::to_vec_pretty(&tree).ok()?
    })
}

fn count_nodes(value: &Value) -> usize {
    1 + match value {
        Value::Array(items) => items.iter().map(count_nodes).sum(),
        Value::Object(map) => map.values().map(count_nodes).sum(),
        _ => 0,
    }
}

fn nth_node<'a>(value: &'a mut Value, k: &mut usize) -> Option<&'a mut Value> {
    if *k == 0 {
        return Some(value);
    }
    *k -= 1;
    match value {
        Value::Array(items) => items.iter_mut().find_map(|item| nth_node(item, k)),
        Value::Object(map) => map.values_mut().find_map(|item| nth_node(item, k)),
        _ => None,
    }
}

fn random_node(value: &Value, rng: &mut Rng) -> Value {
    let mut copy = value.clone();
    let mut k = rng.below(count_nodes(value));
    nth_node(&mut copy, &mut k).cloned().unwrap_or(Value::Null)
}

fn edge_value(rng: &mut Rng, words: &[&str]) -> Value {
    match rng.below(6) {
        0 => Value::String((*rng.pick(words)).to_owned()),
        1 => serde_json::json!(*rng.pick(&[
            0i64, -1, 1, 2, 3, 5120, 5121, 5123, 5125, 5126, 4, 255, 65535
        ])),
        2 => serde_json::json!(*rng.pick(&[4294967295u64, 4294967296, u64::MAX, 1 << 53, 1 << 31])),
        3 => serde_json::json!(*rng.pick(&[0.5, -0.0, 1e308, -1e308, 5e-324, 1e-300, 1e15])),
        4 => Value::Array(
            (0..rng.below(5))
                .map(|_| serde_json::json!(rng.below(4)))
                .collect(),
        ),
        _ => [Value::Null, Value::Bool(true), serde_json::json!({})][rng.below(3)].clone(),
    }
}

fn mutate_tree(tree: &mut Value, donors: &[Value], rng: &mut Rng, words: &[&str]) {
    let donor = if donors.is_empty() || rng.chance(2) {
        random_node(tree, rng)
    } else {
        let d = rng.pick(donors);
        random_node(d, rng)
    };
    let mut k = rng.below(count_nodes(tree));
    let Some(node) = nth_node(tree, &mut k) else {
        return;
    };
    match node {
        Value::Array(items) if !items.is_empty() && rng.chance(2) => match rng.below(4) {
            0 => {
                let i = rng.below(items.len());
                items.remove(i);
            }
            1 => {
                let i = rng.below(items.len());
                let copies = 1 + rng.below_rarely(8, 2000, 4);
                let item = items[i].clone();
                items.extend(std::iter::repeat_n(item, copies));
            }
            2 => items.push(donor),
            _ => items.reverse(),
        },
        Value::Object(map) if rng.chance(2) => {
            if !map.is_empty() && rng.chance(3) {
                let key = map
                    .keys()
                    .nth(rng.below(map.len()))
                    .cloned()
                    .unwrap_or_default();
                map.remove(&key);
            } else {
                let value = if rng.chance(2) {
                    donor
                } else {
                    edge_value(rng, words)
                };
                map.insert((*rng.pick(words)).to_owned(), value);
            }
        }
        _ => {
            *node = match rng.below(4) {
                0 => donor,
                1 => Value::Array(vec![node.take()]),
                _ => edge_value(rng, words),
            }
        }
    }
}

const BASE64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

fn base64_decode(text: &str) -> Vec<u8> {
    let mut out = Vec::new();
    let (mut bits, mut held) = (0u32, 0u32);
    for c in text.bytes() {
        let Some(v) = BASE64.iter().position(|&b| b == c) else {
            continue;
        };
        bits = bits << 6 | v as u32;
        held += 6;
        if held >= 8 {
            held -= 8;
            out.push((bits >> held) as u8);
        }
    }
    out
}

fn base64_encode(bytes: &[u8]) -> String {
    let mut out = String::new();
    for chunk in bytes.chunks(3) {
        let n = chunk.iter().fold(0u32, |n, &b| n << 8 | u32::from(b)) << (8 * (3 - chunk.len()));
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(char::from(BASE64[(n >> (18 - 6 * i) & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// glTF: the JSON tree, a data-URI buffer's bytes (its `byteLength` kept or fixed), or
/// a GLB's JSON and binary chunks, rebuilt with right lengths and padding.
fn gltf_mutant(input: &[u8], corpus: &[Vec<u8>], rng: &mut Rng) -> Option<Vec<u8>> {
    if input.starts_with(b"glTF") {
        return glb_mutant(input, corpus, rng);
    }
    let mut tree: Value = serde_json::from_slice(input).ok()?;
    if rng.chance(2)
        && let Some(buffers) = tree.get_mut("buffers").and_then(Value::as_array_mut)
        && !buffers.is_empty()
    {
        let i = rng.below(buffers.len());
        let buffer = &mut buffers[i];
        let uri = buffer.get("uri").and_then(Value::as_str).unwrap_or("");
        let prefix = "data:application/octet-stream;base64,";
        if let Some(data) = uri.strip_prefix(prefix) {
            let bytes = bytes_mutant(&base64_decode(data), &[], rng);
            if rng.chance(2) {
                buffer["byteLength"] = serde_json::json!(bytes.len());
            }
            buffer["uri"] = Value::String(format!("{prefix}{}", base64_encode(&bytes)));
            return serde_json::to_vec(&tree).ok();
        }
    }
    json_mutant(input, corpus, rng, GLTF_WORDS)
}

fn glb_mutant(input: &[u8], corpus: &[Vec<u8>], rng: &mut Rng) -> Option<Vec<u8>> {
    let u32_at = |at: usize| -> Option<u32> {
        Some(u32::from_le_bytes(input.get(at..at + 4)?.try_into().ok()?))
    };
    let mut chunks: Vec<(u32, Vec<u8>)> = Vec::new();
    let mut at = 12;
    while at + 8 <= input.len() {
        let length = u32_at(at)? as usize;
        let kind = u32_at(at + 4)?;
        let data = input.get(at + 8..at + 8 + length)?.to_vec();
        chunks.push((kind, data));
        at += 8 + length;
    }
    if chunks.is_empty() {
        return None;
    }
    let i = rng.below(chunks.len());
    let json_kind = u32::from_le_bytes(*b"JSON");
    let (kind, data) = &mut chunks[i];
    if *kind == json_kind {
        let texts: Vec<Vec<u8>> = corpus
            .iter()
            .filter(|c| c.starts_with(b"{"))
            .cloned()
            .collect();
        *data = json_mutant(data, &texts, rng, GLTF_WORDS)?;
        while data.len() % 4 != 0 {
            data.push(b' ');
        }
    } else {
        *data = bytes_mutant(data, &[], rng);
        while data.len() % 4 != 0 {
            data.push(0);
        }
    }
    let mut out = b"glTF".to_vec();
    out.extend(2u32.to_le_bytes());
    let total = 12 + chunks.iter().map(|(_, d)| 8 + d.len()).sum::<usize>();
    out.extend((total as u32).to_le_bytes());
    for (kind, data) in &chunks {
        out.extend((data.len() as u32).to_le_bytes());
        out.extend(kind.to_le_bytes());
        out.extend(data);
    }
    Some(out)
}

// ---- WKT tokens --------------------------------------------------------------------------

const WKT_WORDS: &[&str] = &[
    "POINT",
    "MULTIPOINT",
    "LINESTRING",
    "MULTILINESTRING",
    "POLYGON",
    "MULTIPOLYGON",
    "GEOMETRYCOLLECTION",
    "TRIANGLE",
    "TIN",
    "CIRCULARSTRING",
    "EMPTY",
    "Z",
    "M",
    "ZM",
    "SRID=4326;",
    "SRID=3067;",
    "SRID=;",
    "(",
    ")",
    ",",
    ";",
    "\n",
];

fn wkt_tokens(text: &str) -> Vec<String> {
    let mut tokens = Vec::new();
    let mut word = String::new();
    for c in text.chars() {
        if c.is_whitespace() || "(),;".contains(c) {
            if !word.is_empty() {
                tokens.push(std::mem::take(&mut word));
            }
            if !c.is_whitespace() || c == '\n' {
                tokens.push(c.to_string());
            }
        } else {
            word.push(c);
        }
    }
    if !word.is_empty() {
        tokens.push(word);
    }
    tokens
}

fn wkt_mutant(input: &[u8], corpus: &[Vec<u8>], rng: &mut Rng) -> Vec<u8> {
    let mut tokens = wkt_tokens(&String::from_utf8_lossy(input));
    for _ in 0..1 + rng.below(4) {
        let n = tokens.len();
        let at = rng.below(n + 1);
        match rng.below(7) {
            0 if n > 0 => tokens[at.min(n - 1)] = (*rng.pick(WKT_WORDS)).to_owned(),
            1 if n > 0 => tokens[at.min(n - 1)] = (*rng.pick(NUMBERS)).to_owned(),
            2 if n > 0 => {
                tokens.remove(at.min(n - 1));
            }
            3 if n > 0 => {
                let from = rng.below(n);
                let to = (from + 1 + rng.below(24)).min(n);
                let piece = tokens[from..to].to_vec();
                let times = 1 + rng.below_rarely(8, 500, 3);
                for _ in 0..times {
                    tokens.splice(at..at, piece.iter().cloned());
                }
            }
            4 => {
                let depth = 1 + rng.below_rarely(8, 300, 3);
                tokens.splice(at..at, std::iter::repeat_n("(".to_owned(), depth));
            }
            5 if !corpus.is_empty() => {
                let other = wkt_tokens(&String::from_utf8_lossy(&corpus[rng.below(corpus.len())]));
                if !other.is_empty() {
                    let from = rng.below(other.len());
                    let to = (from + 1 + rng.below(32)).min(other.len());
                    tokens.splice(at..at, other[from..to].iter().cloned());
                }
            }
            _ => tokens.insert(at, (*rng.pick(WKT_WORDS)).to_owned()),
        }
    }
    let sep = *rng.pick(&[" ", " ", "", "\t", "  \n"]);
    tokens.join(sep).into_bytes()
}

// ---- lines: text and OBJ -------------------------------------------------------------------

fn lines_of(input: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(input)
        .lines()
        .map(str::to_owned)
        .collect()
}

fn mutate_lines(lines: &mut Vec<String>, rng: &mut Rng, fresh: &dyn Fn(&mut Rng) -> String) {
    for _ in 0..1 + rng.below(4) {
        let n = lines.len();
        let at = rng.below(n + 1);
        match rng.below(6) {
            0 => lines.insert(at, fresh(rng)),
            1 if n > 0 => lines[at.min(n - 1)] = fresh(rng),
            2 if n > 0 => {
                lines.remove(at.min(n - 1));
            }
            3 if n > 0 => {
                let line = lines[rng.below(n)].clone();
                let times = 1 + rng.below_rarely(8, 3000, 3);
                lines.splice(at..at, std::iter::repeat_n(line, times));
            }
            4 if n > 0 => {
                // One field of a line becomes an edge number.
                let i = at.min(n - 1);
                let mut fields: Vec<String> =
                    lines[i].split_whitespace().map(str::to_owned).collect();
                if !fields.is_empty() {
                    let f = rng.below(fields.len());
                    fields[f] = (*rng.pick(NUMBERS)).to_owned();
                    lines[i] = fields.join(" ");
                }
            }
            _ if n > 1 => {
                let (a, b) = (rng.below(n), rng.below(n));
                lines.swap(a, b);
            }
            _ => lines.push(fresh(rng)),
        }
    }
}

fn joined(lines: &[String], rng: &mut Rng) -> Vec<u8> {
    let end = *rng.pick(&["\n", "\n", "\r\n", "\r"]);
    let mut text = lines.join(end);
    if rng.chance(2) {
        text.push_str(end);
    }
    text.into_bytes()
}

fn text_line(rng: &mut Rng) -> String {
    let sep = *rng.pick(&[" ", ",", "\t", ";", " , ", "|"]);
    match rng.below(5) {
        0 => rng
            .pick(&[
                "x y",
                "x,y",
                "lon,lat",
                "easting northing",
                "id x y z",
                "X;Y",
                "a b c",
            ])
            .replace([' ', ','], sep),
        1 => format!("# {}", rng.pick(NUMBERS)),
        2 => String::new(),
        _ => (0..1 + rng.below(4))
            .map(|_| *rng.pick(NUMBERS))
            .collect::<Vec<_>>()
            .join(sep),
    }
}

fn text_mutant(input: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut lines = lines_of(input);
    mutate_lines(&mut lines, rng, &text_line);
    joined(&lines, rng)
}

fn obj_index(rng: &mut Rng) -> String {
    let i = *rng.pick(&[
        "1",
        "2",
        "3",
        "4",
        "-1",
        "-2",
        "0",
        "999999",
        "-999999",
        "4294967296",
    ]);
    match rng.below(4) {
        0 => format!("{i}/{i}"),
        1 => format!("{i}//{}", rng.pick(&["1", "x", ""])),
        2 => format!("{i}/1/1"),
        _ => i.to_owned(),
    }
}

fn obj_line(rng: &mut Rng) -> String {
    let number = |rng: &mut Rng| {
        if rng.chance(2) {
            rng.below(5).to_string()
        } else {
            (*rng.pick(NUMBERS)).to_owned()
        }
    };
    match rng.below(9) {
        0..=2 => {
            let n = *rng.pick(&[3, 3, 2, 4, 1, 6]);
            let coords: Vec<String> = (0..n).map(|_| number(rng)).collect();
            format!("v {}", coords.join(" "))
        }
        3 | 4 => {
            let n = *rng.pick(&[3, 3, 4, 2, 1, 0, 8]);
            let refs: Vec<String> = (0..n).map(|_| obj_index(rng)).collect();
            format!("{} {}", rng.pick(&["f", "f", "l", "p"]), refs.join(" "))
        }
        5 => format!(
            "{} {} {}",
            rng.pick(&["vt", "vn", "vp"]),
            number(rng),
            number(rng)
        ),
        6 => format!("{} x", rng.pick(&["o", "g", "usemtl", "mtllib", "s"])),
        7 => format!("v {} {} \\", number(rng), number(rng)),
        _ => (*rng.pick(&["#", "", "f", "v", "x 1 2", "\u{feff}v 1 2 3"])).to_owned(),
    }
}

fn obj_mutant(input: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut lines = lines_of(input);
    mutate_lines(&mut lines, rng, &obj_line);
    joined(&lines, rng)
}

// ---- images ------------------------------------------------------------------------------

fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            crc = if crc & 1 == 1 {
                crc >> 1 ^ 0xedb8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// A freshly drawn image (random size, pattern, colour type; PNG or JPEG), or the PNG
/// `input` with one chunk changed and its CRC made right again.
fn image_mutant(input: &[u8], rng: &mut Rng) -> Option<Vec<u8>> {
    if rng.chance(2) || !input.starts_with(b"\x89PNG\r\n\x1a\n") {
        return drawn_image(rng);
    }
    let mut chunks: Vec<([u8; 4], Vec<u8>)> = Vec::new();
    let mut at = 8;
    while at + 12 <= input.len() {
        let length = u32::from_be_bytes(input[at..at + 4].try_into().ok()?) as usize;
        let kind: [u8; 4] = input[at + 4..at + 8].try_into().ok()?;
        let data = input.get(at + 8..at + 8 + length)?.to_vec();
        chunks.push((kind, data));
        at += 12 + length;
    }
    if chunks.is_empty() {
        return None;
    }
    let i = rng.below(chunks.len());
    match rng.below(4) {
        0 if &chunks[i].0 == b"IHDR" && chunks[i].1.len() == 13 => {
            // Width, height, bit depth, colour type, interlace: edge values.
            let data = &mut chunks[i].1;
            let field = rng.below(5);
            match field {
                0 | 1 => {
                    let v = *rng.pick(&[0u32, 1, 2, 65535, 20000, 100_000, 1 << 31, u32::MAX]);
                    data[field * 4..field * 4 + 4].copy_from_slice(&v.to_be_bytes());
                }
                _ => data[6 + field] = *rng.pick(&[0u8, 1, 2, 3, 4, 6, 8, 16, 255]),
            }
        }
        1 => {
            let chunk = chunks[i].clone();
            chunks.insert(rng.below(chunks.len() + 1), chunk);
        }
        2 if chunks.len() > 1 => {
            chunks.remove(i);
        }
        _ => chunks[i].1 = bytes_mutant(&chunks[i].1, &[], rng),
    }
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    for (kind, data) in &chunks {
        out.extend((data.len() as u32).to_be_bytes());
        let mut crc_input = kind.to_vec();
        crc_input.extend(data);
        out.extend(&crc_input);
        out.extend(crc32(&crc_input).to_be_bytes());
    }
    Some(out)
}

fn drawn_image(rng: &mut Rng) -> Option<Vec<u8>> {
    use image::{DynamicImage, GrayImage, ImageFormat, Luma};
    let big = rng.chance(10);
    let w = 1 + rng.below(if big { 400 } else { 40 }) as u32;
    let h = 1 + rng.below(if big { 400 } else { 40 }) as u32;
    let pattern = rng.below(6);
    let (cx, cy, r) = (
        rng.below(w as usize) as f64,
        rng.below(h as usize) as f64,
        1.0 + rng.below(30) as f64,
    );
    let seed = rng.next();
    let gray = GrayImage::from_fn(w, h, |x, y| {
        let (fx, fy) = (f64::from(x), f64::from(y));
        let on = match pattern {
            0 => (fx - cx).hypot(fy - cy) < r,
            1 => (x + y) % 2 == 0,
            2 => ((u64::from(x) * 31 + u64::from(y) * 17) ^ seed).is_multiple_of(3),
            3 => x == 0 || y == 0 || x + 1 == w || y + 1 == h,
            4 => (fx - cx).hypot(fy - cy) < r && (fx - cx).hypot(fy - cy) > r / 2.0,
            _ => x % 5 < 2,
        };
        Luma([if on { 230 } else { 20 }])
    });
    let picture = match rng.below(6) {
        0 => DynamicImage::ImageLuma8(gray),
        1 => DynamicImage::ImageLuma8(gray).into_luma_alpha8().into(),
        2 => DynamicImage::ImageLuma8(gray).into_rgb8().into(),
        3 => DynamicImage::ImageLuma8(gray).into_rgba8().into(),
        4 => DynamicImage::ImageLuma8(gray).into_luma16().into(),
        _ => DynamicImage::ImageLuma8(gray).into_rgba16().into(),
    };
    let format = if rng.chance(4) {
        ImageFormat::Jpeg
    } else {
        ImageFormat::Png
    };
    let picture = if format == ImageFormat::Jpeg {
        DynamicImage::ImageRgb8(picture.into_rgb8())
    } else {
        picture
    };
    let mut out = std::io::Cursor::new(Vec::new());
    picture.write_to(&mut out, format).ok()?;
    Some(out.into_inner())
}

// ---- SVG -----------------------------------------------------------------------------------

fn svg_number(rng: &mut Rng) -> String {
    match rng.below(4) {
        0 => (*rng.pick(NUMBERS)).to_owned(),
        1 => format!("-{}", rng.below(50)),
        _ => rng.below(50).to_string(),
    }
}

fn path_data(rng: &mut Rng) -> String {
    let mut d = String::new();
    for _ in 0..1 + rng.below_rarely(10, 400, 12) {
        let command = *rng.pick(&[
            'M', 'm', 'L', 'l', 'H', 'h', 'V', 'v', 'C', 'c', 'S', 's', 'Q', 'q', 'T', 't', 'A',
            'a', 'Z', 'z',
        ]);
        let arity = match command.to_ascii_uppercase() {
            'M' | 'L' | 'T' => 2,
            'H' | 'V' => 1,
            'C' => 6,
            'S' | 'Q' => 4,
            'A' => 7,
            _ => 0,
        };
        d.push(command);
        for i in 0..arity {
            d.push(' ');
            if command.eq_ignore_ascii_case(&'A') && (i == 3 || i == 4) {
                let flag: &&str = rng.pick(&["0", "1", "2"]);
                d.push_str(flag);
            } else {
                d.push_str(&svg_number(rng));
            }
        }
        d.push(' ');
    }
    d
}

fn svg_mutant(input: &[u8], rng: &mut Rng) -> Vec<u8> {
    let text = String::from_utf8_lossy(input).into_owned();
    let element = match rng.below(4) {
        0 => format!(
            "<g transform=\"{}\"><path d=\"{}\"/></g>",
            rng.pick(&[
                "scale(0)",
                "translate(1e308 0)",
                "rotate(45)",
                "matrix(1 0 0 1 0 0)"
            ]),
            path_data(rng)
        ),
        1 => format!(
            "<{} x=\"{}\" y=\"{}\" width=\"{}\" r=\"{}\"/>",
            rng.pick(&["rect", "circle", "ellipse", "polygon", "line"]),
            svg_number(rng),
            svg_number(rng),
            svg_number(rng),
            svg_number(rng)
        ),
        _ => format!("<path d=\"{}\"/>", path_data(rng)),
    };
    if rng.chance(3) || !text.contains("</svg>") {
        return format!("<svg xmlns=\"http://www.w3.org/2000/svg\">{element}</svg>").into_bytes();
    }
    text.replacen("</svg>", &format!("{element}</svg>"), 1)
        .into_bytes()
}

// ---- LAS and shapefile ---------------------------------------------------------------------

/// A LAS file written from random points (with or without a CRS), then, often, one
/// header field or point byte changed: counts, offsets, record length, format, scales.
fn las_mutant(input: &[u8], rng: &mut Rng) -> Option<Vec<u8>> {
    let mut bytes = if rng.chance(2) {
        let n = rng.below_rarely(10, 2000, 30);
        let values = [0.0, 1.0, -1.0, 2.5, 1e6, -1e6, 1e9, 0.001];
        let points: Vec<([f64; 2], u8)> = (0..n)
            .map(|_| {
                (
                    [*rng.pick(&values) + rng.below(9) as f64, *rng.pick(&values)],
                    rng.below(20) as u8,
                )
            })
            .collect();
        let wkt = rng.chance(3).then_some("PROJCS[\"x\"]");
        outliner::io::las_read::write(&points, wkt).ok()?
    } else {
        input.to_vec()
    };
    if bytes.len() < 375 || rng.chance(4) {
        return Some(bytes);
    }
    // (offset, width) of the LAS 1.4 header fields a reader trusts.
    let fields: &[(usize, usize)] = &[
        (24, 1),  // version major
        (25, 1),  // version minor
        (94, 2),  // header size
        (96, 4),  // offset to point data
        (100, 4), // number of VLRs
        (104, 1), // point format
        (105, 2), // point record length
        (107, 4), // legacy point count
        (131, 8), // x scale
        (155, 8), // x offset
        (235, 8), // start of first EVLR
        (243, 4), // number of EVLRs
        (247, 8), // point count
    ];
    let &(at, width) = rng.pick(fields);
    let value: u64 = *rng.pick(&[
        0,
        1,
        2,
        6,
        10,
        127,
        255,
        375,
        65535,
        u64::from(u32::MAX),
        u64::MAX,
    ]);
    let le = value.to_le_bytes();
    if width == 8 && rng.chance(2) {
        let scale = *rng.pick(&[0.0, -1.0, 1e-300, 1e300, f64::NAN, f64::INFINITY]);
        bytes[at..at + 8].copy_from_slice(&scale.to_le_bytes());
    } else {
        bytes[at..at + width].copy_from_slice(&le[..width]);
    }
    Some(bytes)
}

/// A shapefile with one header or record field set to an edge value: file length, shape
/// type, bounding box, record lengths, part and point counts.
fn shapefile_mutant(input: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut bytes = input.to_vec();
    if bytes.len() < 100 {
        return bytes;
    }
    let big_endian = |b: &mut Vec<u8>, at: usize, v: u32| {
        if at + 4 <= b.len() {
            b[at..at + 4].copy_from_slice(&v.to_be_bytes());
        }
    };
    let little = |b: &mut Vec<u8>, at: usize, v: u32| {
        if at + 4 <= b.len() {
            b[at..at + 4].copy_from_slice(&v.to_le_bytes());
        }
    };
    let value = *rng.pick(&[0u32, 1, 2, 3, 5, 8, 15, 28, 31, 1000, 0x7fff_ffff, u32::MAX]);
    match rng.below(6) {
        0 => big_endian(&mut bytes, 24, value), // file length in 16-bit words
        1 => little(&mut bytes, 32, value),     // shape type
        2 => {
            let at = 36 + 8 * rng.below(8); // bounding box
            let v = *rng.pick(&[f64::NAN, f64::INFINITY, 1e308, -0.0]);
            bytes[at..at + 8].copy_from_slice(&v.to_le_bytes());
        }
        3 => big_endian(&mut bytes, 104, value), // first record's length
        4 => little(&mut bytes, 108 + 4 + 32 + 4 * rng.below(2), value), // parts, points
        _ => {
            let at = 100 + rng.below(bytes.len() - 100);
            bytes[at] = rng.next() as u8;
        }
    }
    bytes
}
