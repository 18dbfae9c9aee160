//! The xlsx package of a workbook of number tables, written directly: a zip archive of a few
//! XML parts (content types, relationships, the workbook, styles, shared strings, one part
//! per sheet).
//!
//! Written here rather than through a general workbook writer because of what dominates a
//! large table's time, deflating its sheets: a general writer deflates each part in one
//! stream on one thread. Here each sheet is cut into pieces of rows, and every piece is
//! written and deflated on its own (rayon). A piece that is not a sheet's last ends with a
//! sync flush, so it stops on a byte boundary without closing the stream, and the pieces laid
//! end to end are one valid deflate stream; the CRC of the whole part is combined from the
//! pieces' CRCs. No piece looks back into the one before, which costs a few per cent of size.
//!
//! Every sheet has the same shape: a header row of strings from B1, a label column of strings
//! from A2, and a number in every other cell, rounded to 6 decimals and shown with six.
//! Strings go to the shared-string table, as spreadsheet programs write them.

use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::fmt::Write as _;

use flate2::{Compress, Compression, FlushCompress, Status};
use rayon::prelude::*;
use rust_xlsxwriter::XlsxError;

/// One sheet: `value(row, column)` fills the cell below header `column` and right of label
/// `row` (both 0-based, not counting the header row and the label column).
pub struct TableSheet<'a> {
    /// The sheet's name, on its tab.
    pub name: &'a str,
    /// Width of the label column, in characters of the default font.
    pub label_width_chars: f64,
    /// Column headers from B1.
    pub headers: &'a [String],
    /// Row labels from A2.
    pub labels: &'a [String],
    /// The number of a cell, before rounding to 6 decimals.
    pub value: &'a (dyn Fn(usize, usize) -> f64 + Sync),
}

/// Columns and rows of a sheet, as spreadsheet programs allow them.
const MAX_COLUMNS: usize = 16_384;
const MAX_ROWS: usize = 1_048_576;

/// Uncompressed bytes a piece of a sheet aims at: large enough that a piece's set-up and its
/// lost back-references cost little, small enough that the pieces share out over the cores.
const PIECE_BYTES: usize = 256 * 1024;

/// Bytes a number cell takes, about, for sizing pieces and buffers.
const CELL_BYTES: usize = 36;

/// The cell style of the numbers (index into `cellXfs` of the styles part).
const NUMBER_STYLE: &str = "1";

/// The workbook of `sheets`, its sheets deflated at `level` (0 stored … 9 smallest).
pub fn table_workbook(sheets: &[TableSheet], level: u8) -> Result<Vec<u8>, XlsxError> {
    for s in sheets {
        if s.headers.len() + 1 > MAX_COLUMNS || s.labels.len() + 1 > MAX_ROWS {
            return Err(XlsxError::RowColumnLimitError);
        }
    }
    let level = Compression::new(u32::from(level.min(9)));
    let strings = SharedStrings::of(sheets);
    // Every piece of every sheet, in order: (sheet, first row, rows, last of its sheet).
    let mut pieces: Vec<(usize, usize, usize, bool)> = Vec::new();
    for (index, s) in sheets.iter().enumerate() {
        let rows = s.labels.len() + 1;
        let per_piece = (PIECE_BYTES / (CELL_BYTES * (s.headers.len() + 1))).max(1);
        let mut first = 0;
        while first < rows {
            let n = per_piece.min(rows - first);
            pieces.push((index, first, n, first + n == rows));
            first += n;
        }
    }
    let deflated: Vec<Deflated> = pieces
        .par_iter()
        .map(|&(index, first, n, last)| {
            let xml = sheet_piece(&sheets[index], index == 0, &strings, first, n, last);
            Deflated::of(&xml, level, last)
        })
        .collect::<Result<_, _>>()?;
    let mut zip = ZipWriter::default();
    zip.add(
        "[Content_Types].xml",
        &Deflated::of(content_types(sheets.len()).as_bytes(), level, true)?,
    );
    for (name, part) in [
        ("_rels/.rels", ROOT_RELS.to_string()),
        ("docProps/app.xml", app_properties(sheets)),
        ("docProps/core.xml", CORE_PROPERTIES.to_string()),
        ("xl/workbook.xml", workbook(sheets)),
        ("xl/_rels/workbook.xml.rels", workbook_rels(sheets.len())),
        ("xl/styles.xml", STYLES.to_string()),
        ("xl/sharedStrings.xml", strings.part()),
    ] {
        zip.add(name, &Deflated::of(part.as_bytes(), level, true)?);
    }
    let mut at = 0;
    for index in 0..sheets.len() {
        let mut whole = Deflated::default();
        while at < pieces.len() && pieces[at].0 == index {
            whole.append(&deflated[at]);
            at += 1;
        }
        zip.add(&format!("xl/worksheets/sheet{}.xml", index + 1), &whole);
    }
    zip.finish()
}

/// The strings of every sheet, each once, numbered in order of first use.
struct SharedStrings<'a> {
    index: HashMap<&'a str, usize>,
    unique: Vec<&'a str>,
    uses: usize,
}

impl<'a> SharedStrings<'a> {
    fn of(sheets: &[TableSheet<'a>]) -> Self {
        let mut this = Self {
            index: HashMap::new(),
            unique: Vec::new(),
            uses: 0,
        };
        for s in sheets {
            for text in s.headers.iter().chain(s.labels) {
                this.uses += 1;
                if let Entry::Vacant(slot) = this.index.entry(text.as_str()) {
                    slot.insert(this.unique.len());
                    this.unique.push(text);
                }
            }
        }
        this
    }

    fn get(&self, text: &str) -> usize {
        self.index[text]
    }

    fn part(&self) -> String {
        let mut xml = format!(
            "{XML_HEAD}<sst xmlns=\"{MAIN_NS}\" count=\"{}\" uniqueCount=\"{}\">",
            self.uses,
            self.unique.len()
        );
        for text in &self.unique {
            let keep = text.starts_with(char::is_whitespace) || text.ends_with(char::is_whitespace);
            xml.push_str(if keep {
                "<si><t xml:space=\"preserve\">"
            } else {
                "<si><t>"
            });
            escape_into(&mut xml, text);
            xml.push_str("</t></si>");
        }
        xml.push_str("</sst>");
        xml
    }
}

/// `rows` rows of a sheet from row `first` (0 is the header row), with the part's opening
/// before row 0 and its closing after the last row. The `selected` sheet is the one shown
/// when the workbook opens.
fn sheet_piece(
    sheet: &TableSheet,
    selected: bool,
    strings: &SharedStrings,
    first: usize,
    rows: usize,
    last: bool,
) -> Vec<u8> {
    let columns = sheet.headers.len();
    let mut xml: Vec<u8> = Vec::with_capacity(rows * (columns + 1) * CELL_BYTES + 1024);
    let letters: Vec<String> = (0..=columns).map(column_letters).collect();
    if first == 0 {
        xml.extend_from_slice(sheet_opening(sheet, selected).as_bytes());
    }
    let mut number = [0u8; 40];
    for row in first..first + rows {
        let r = (row + 1).to_string();
        xml.extend_from_slice(b"<row r=\"");
        xml.extend_from_slice(r.as_bytes());
        xml.extend_from_slice(b"\">");
        let string_cell = |xml: &mut Vec<u8>, column: usize, text: &str| {
            xml.extend_from_slice(b"<c r=\"");
            xml.extend_from_slice(letters[column].as_bytes());
            xml.extend_from_slice(r.as_bytes());
            xml.extend_from_slice(b"\" t=\"s\"><v>");
            xml.extend_from_slice(strings.get(text).to_string().as_bytes());
            xml.extend_from_slice(b"</v></c>");
        };
        if row == 0 {
            for (j, h) in sheet.headers.iter().enumerate() {
                string_cell(&mut xml, 1 + j, h);
            }
        } else {
            string_cell(&mut xml, 0, &sheet.labels[row - 1]);
            for j in 0..columns {
                xml.extend_from_slice(b"<c r=\"");
                xml.extend_from_slice(letters[1 + j].as_bytes());
                xml.extend_from_slice(r.as_bytes());
                xml.extend_from_slice(b"\" s=\"");
                xml.extend_from_slice(NUMBER_STYLE.as_bytes());
                xml.extend_from_slice(b"\"><v>");
                let n = six_decimals((sheet.value)(row - 1, j), &mut number);
                xml.extend_from_slice(n);
                xml.extend_from_slice(b"</v></c>");
            }
        }
        xml.extend_from_slice(b"</row>");
    }
    if last {
        xml.extend_from_slice(
            b"</sheetData><pageMargins left=\"0.7\" right=\"0.7\" top=\"0.75\" bottom=\"0.75\" \
              header=\"0.3\" footer=\"0.3\"/></worksheet>",
        );
    }
    xml
}

/// A sheet part up to its first row: its extent, view, column widths and the number style
/// of the value columns (so that cells typed into them later show six decimals too).
fn sheet_opening(sheet: &TableSheet, selected: bool) -> String {
    let columns = sheet.headers.len();
    let last_cell = format!("{}{}", column_letters(columns), sheet.labels.len() + 1);
    let mut xml = format!(
        "{XML_HEAD}<worksheet xmlns=\"{MAIN_NS}\" xmlns:r=\"{REL_NS}\"><dimension ref=\"A1:{last_cell}\"/>\
         <sheetViews><sheetView{} workbookViewId=\"0\"/></sheetViews>\
         <sheetFormatPr defaultRowHeight=\"15\"/><cols>\
         <col min=\"1\" max=\"1\" width=\"{}\" customWidth=\"1\"/>",
        if selected { " tabSelected=\"1\"" } else { "" },
        stored_width(sheet.label_width_chars)
    );
    if columns > 0 {
        let _ = write!(
            xml,
            "<col min=\"2\" max=\"{}\" width=\"{}\" style=\"{NUMBER_STYLE}\"/>",
            columns + 1,
            stored_width(8.43)
        );
    }
    xml.push_str("</cols><sheetData>");
    xml
}

/// A column width as the file stores it: characters of the default font (7 px digits) with
/// the cell's 5 px of padding, in 1/256 of a character.
fn stored_width(chars: f64) -> f64 {
    ((chars * 7.0 + 5.0) / 7.0 * 256.0).trunc() / 256.0
}

/// "A" for column 0, "Z" for 25, "AA" for 26, …
fn column_letters(column: usize) -> String {
    let mut n = column + 1;
    let mut out = Vec::new();
    while n > 0 {
        let d = (n - 1) % 26;
        out.push(b'A' + d as u8);
        n = (n - 1) / 26;
    }
    out.reverse();
    String::from_utf8(out).unwrap_or_default()
}

/// `value` rounded to 6 decimals, written with at most 6 and no trailing zeros (but at least
/// one).
///
/// The digits are those of the integer n = round(value·10⁶), so the text is n/10⁶ exactly,
/// and a reader parses it to the double nearest n/10⁶: the same double as the division
/// n / 1e6, which is correctly rounded from exact operands ([`crate::labels::round6`]).
fn six_decimals(value: f64, buf: &mut [u8; 40]) -> &[u8] {
    let scaled = (value * 1e6).round();
    // Beyond 2⁵³ the integer is no longer exact; such values are written in exponent form as
    // Rust prints them (the shortest text that reads back as the same double; at most 24 bytes).
    if scaled.is_nan() || scaled.abs() >= 9_007_199_254_740_992.0 {
        let mut s = String::new();
        let _ = write!(s, "{:e}", crate::labels::round6(value));
        let n = s.len().min(buf.len());
        buf[..n].copy_from_slice(&s.as_bytes()[..n]);
        return &buf[..n];
    }
    let n = scaled as i64;
    let mut magnitude = n.unsigned_abs();
    // Digits from the right: the fraction's six (trailing zeros dropped), then the integer.
    let end = buf.len();
    let mut at = end;
    let mut fraction = magnitude % 1_000_000;
    magnitude /= 1_000_000;
    if fraction != 0 {
        let mut digits = 6;
        while fraction.is_multiple_of(10) {
            fraction /= 10;
            digits -= 1;
        }
        for _ in 0..digits {
            at -= 1;
            buf[at] = b'0' + (fraction % 10) as u8;
            fraction /= 10;
        }
        at -= 1;
        buf[at] = b'.';
    } else {
        // "1.0", not "1": readers that type a cell by its text (openpyxl) then read every
        // cell of the table as a float.
        at -= 2;
        buf[at..at + 2].copy_from_slice(b".0");
    }
    loop {
        at -= 1;
        buf[at] = b'0' + (magnitude % 10) as u8;
        magnitude /= 10;
        if magnitude == 0 {
            break;
        }
    }
    if n < 0 {
        at -= 1;
        buf[at] = b'-';
    }
    &buf[at..end]
}

/// Text as XML character data: the three markup characters escaped, and control characters,
/// which XML cannot carry, written as spreadsheet programs escape them (`_x0001_`).
fn escape_into(out: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\t' | '\n' | '\r' => out.push(c),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "_x{:04X}_", c as u32);
            }
            c => out.push(c),
        }
    }
}

const XML_HEAD: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n";
const MAIN_NS: &str = "http://schemas.openxmlformats.org/spreadsheetml/2006/main";
const REL_NS: &str = "http://schemas.openxmlformats.org/officeDocument/2006/relationships";
const PACKAGE_REL_NS: &str = "http://schemas.openxmlformats.org/package/2006/relationships";

fn content_types(sheets: usize) -> String {
    let ml = "application/vnd.openxmlformats-officedocument.spreadsheetml";
    let mut xml = format!(
        "{XML_HEAD}<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\
         <Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\
         <Default Extension=\"xml\" ContentType=\"application/xml\"/>\
         <Override PartName=\"/docProps/app.xml\" ContentType=\"application/vnd.openxmlformats-officedocument.extended-properties+xml\"/>\
         <Override PartName=\"/docProps/core.xml\" ContentType=\"application/vnd.openxmlformats-package.core-properties+xml\"/>\
         <Override PartName=\"/xl/styles.xml\" ContentType=\"{ml}.styles+xml\"/>\
         <Override PartName=\"/xl/sharedStrings.xml\" ContentType=\"{ml}.sharedStrings+xml\"/>\
         <Override PartName=\"/xl/workbook.xml\" ContentType=\"{ml}.sheet.main+xml\"/>"
    );
    for k in 1..=sheets {
        let _ = write!(
            xml,
            "<Override PartName=\"/xl/worksheets/sheet{k}.xml\" ContentType=\"{ml}.worksheet+xml\"/>"
        );
    }
    xml.push_str("</Types>");
    xml
}

const ROOT_RELS: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n\
<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\
<Relationship Id=\"rId1\" Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/officeDocument\" Target=\"xl/workbook.xml\"/>\
<Relationship Id=\"rId2\" Type=\"http://schemas.openxmlformats.org/package/2006/relationships/metadata/core-properties\" Target=\"docProps/core.xml\"/>\
<Relationship Id=\"rId3\" Type=\"http://schemas.openxmlformats.org/officeDocument/2006/relationships/extended-properties\" Target=\"docProps/app.xml\"/>\
</Relationships>";

/// No creation time: the same table gives the same bytes.
const CORE_PROPERTIES: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n\
<cp:coreProperties xmlns:cp=\"http://schemas.openxmlformats.org/package/2006/metadata/core-properties\" \
xmlns:dc=\"http://purl.org/dc/elements/1.1/\"><dc:creator>bench-dragon</dc:creator></cp:coreProperties>";

fn app_properties(sheets: &[TableSheet]) -> String {
    let mut titles = String::new();
    for s in sheets {
        titles.push_str("<vt:lpstr>");
        escape_into(&mut titles, s.name);
        titles.push_str("</vt:lpstr>");
    }
    format!(
        "{XML_HEAD}<Properties xmlns=\"http://schemas.openxmlformats.org/officeDocument/2006/extended-properties\" \
         xmlns:vt=\"http://schemas.openxmlformats.org/officeDocument/2006/docPropsVTypes\">\
         <Application>bench-dragon</Application><HeadingPairs><vt:vector size=\"2\" baseType=\"variant\">\
         <vt:variant><vt:lpstr>Worksheets</vt:lpstr></vt:variant><vt:variant><vt:i4>{n}</vt:i4></vt:variant>\
         </vt:vector></HeadingPairs><TitlesOfParts><vt:vector size=\"{n}\" baseType=\"lpstr\">{titles}\
         </vt:vector></TitlesOfParts></Properties>",
        n = sheets.len()
    )
}

fn workbook(sheets: &[TableSheet]) -> String {
    let mut xml = format!(
        "{XML_HEAD}<workbook xmlns=\"{MAIN_NS}\" xmlns:r=\"{REL_NS}\"><workbookPr/>\
         <bookViews><workbookView/></bookViews><sheets>"
    );
    for (k, s) in sheets.iter().enumerate() {
        xml.push_str("<sheet name=\"");
        escape_into(&mut xml, s.name);
        let _ = write!(xml, "\" sheetId=\"{0}\" r:id=\"rId{0}\"/>", k + 1);
    }
    xml.push_str("</sheets><calcPr calcId=\"124519\" fullCalcOnLoad=\"1\"/></workbook>");
    xml
}

fn workbook_rels(sheets: usize) -> String {
    let mut xml = format!("{XML_HEAD}<Relationships xmlns=\"{PACKAGE_REL_NS}\">");
    for k in 1..=sheets {
        let _ = write!(
            xml,
            "<Relationship Id=\"rId{k}\" Type=\"{REL_NS}/worksheet\" Target=\"worksheets/sheet{k}.xml\"/>"
        );
    }
    let _ = write!(
        xml,
        "<Relationship Id=\"rId{}\" Type=\"{REL_NS}/styles\" Target=\"styles.xml\"/>\
         <Relationship Id=\"rId{}\" Type=\"{REL_NS}/sharedStrings\" Target=\"sharedStrings.xml\"/>\
         </Relationships>",
        sheets + 1,
        sheets + 2
    );
    xml
}

/// Two cell styles: 0 the default, 1 numbers with six decimals (custom format 164).
const STYLES: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"yes\"?>\n\
<styleSheet xmlns=\"http://schemas.openxmlformats.org/spreadsheetml/2006/main\">\
<numFmts count=\"1\"><numFmt numFmtId=\"164\" formatCode=\"0.000000\"/></numFmts>\
<fonts count=\"1\"><font><sz val=\"11\"/><color rgb=\"FF000000\"/><name val=\"Calibri\"/><family val=\"2\"/></font></fonts>\
<fills count=\"2\"><fill><patternFill patternType=\"none\"/></fill><fill><patternFill patternType=\"gray125\"/></fill></fills>\
<borders count=\"1\"><border><left/><right/><top/><bottom/><diagonal/></border></borders>\
<cellStyleXfs count=\"1\"><xf numFmtId=\"0\" fontId=\"0\" fillId=\"0\" borderId=\"0\"/></cellStyleXfs>\
<cellXfs count=\"2\"><xf numFmtId=\"0\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\"/>\
<xf numFmtId=\"164\" fontId=\"0\" fillId=\"0\" borderId=\"0\" xfId=\"0\" applyNumberFormat=\"1\"/></cellXfs>\
<cellStyles count=\"1\"><cellStyle name=\"Normal\" xfId=\"0\" builtinId=\"0\"/></cellStyles>\
<dxfs count=\"0\"/><tableStyles count=\"0\" defaultTableStyle=\"TableStyleMedium9\" defaultPivotStyle=\"PivotStyleLight16\"/>\
</styleSheet>";

/// A deflated stretch of a part: the raw deflate bytes, the CRC-32 and length of what they
/// hold.
#[derive(Default)]
struct Deflated {
    bytes: Vec<u8>,
    crc: crc32fast::Hasher,
    plain_len: u64,
}

impl Deflated {
    /// `plain` deflated on its own; `last` closes the stream, otherwise it ends with a sync
    /// flush so that another piece can follow.
    fn of(plain: &[u8], level: Compression, last: bool) -> Result<Self, XlsxError> {
        let mut c = Compress::new(level, false);
        let mut bytes = Vec::with_capacity(plain.len() / 3 + 1024);
        let flush = if last {
            FlushCompress::Finish
        } else {
            FlushCompress::Sync
        };
        loop {
            if bytes.len() == bytes.capacity() {
                bytes.reserve(bytes.capacity().max(4096));
            }
            let done = c.total_in() as usize;
            let status = c
                .compress_vec(&plain[done..], &mut bytes, flush)
                .map_err(|e| XlsxError::ParameterError(format!("deflate failed: {e}")))?;
            let consumed = c.total_in() as usize == plain.len();
            match status {
                Status::StreamEnd => break,
                // A flush is complete once it stops short of the output's end.
                _ if !last && consumed && bytes.len() < bytes.capacity() => break,
                _ => {}
            }
        }
        let mut crc = crc32fast::Hasher::new();
        crc.update(plain);
        Ok(Self {
            bytes,
            crc,
            plain_len: plain.len() as u64,
        })
    }

    /// This stretch followed by `next`.
    fn append(&mut self, next: &Deflated) {
        self.bytes.extend_from_slice(&next.bytes);
        self.crc.combine(&next.crc);
        self.plain_len += next.plain_len;
    }
}

/// A zip archive of deflated entries, built in memory (no zip64: every size below 4 GiB).
#[derive(Default)]
struct ZipWriter {
    out: Vec<u8>,
    central: Vec<u8>,
    entries: u16,
    too_large: bool,
}

/// 1980-01-01 00:00, the earliest date a zip entry can carry: no clock in the file.
const DOS_DATE: u16 = (1 << 5) | 1;

impl ZipWriter {
    fn add(&mut self, name: &str, data: &Deflated) {
        let offset = self.out.len();
        let fits = |v: u64| u32::try_from(v).ok();
        let (Some(packed), Some(plain), Some(offset)) = (
            fits(data.bytes.len() as u64),
            fits(data.plain_len),
            fits(offset as u64),
        ) else {
            self.too_large = true;
            return;
        };
        let crc = data.crc.clone().finalize();
        let name = name.as_bytes();
        // Shared by the local header and the central directory, from "version needed" on.
        let mut common = Vec::with_capacity(26);
        for v in [20u16, 0, 8, 0, DOS_DATE] {
            common.extend_from_slice(&v.to_le_bytes());
        }
        for v in [crc, packed, plain] {
            common.extend_from_slice(&v.to_le_bytes());
        }
        common.extend_from_slice(&(name.len() as u16).to_le_bytes());
        common.extend_from_slice(&0u16.to_le_bytes());
        self.out.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        self.out.extend_from_slice(&common);
        self.out.extend_from_slice(name);
        self.out.extend_from_slice(&data.bytes);
        self.central
            .extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        self.central.extend_from_slice(&20u16.to_le_bytes());
        self.central.extend_from_slice(&common);
        // Comment length, disk, internal and external attributes, local header offset.
        for v in [0u16, 0, 0] {
            self.central.extend_from_slice(&v.to_le_bytes());
        }
        self.central.extend_from_slice(&0u32.to_le_bytes());
        self.central.extend_from_slice(&offset.to_le_bytes());
        self.central.extend_from_slice(name);
        self.entries += 1;
    }

    fn finish(mut self) -> Result<Vec<u8>, XlsxError> {
        let (Ok(start), Ok(size)) = (
            u32::try_from(self.out.len()),
            u32::try_from(self.central.len()),
        ) else {
            self.too_large = true;
            return self.finish_too_large();
        };
        if self.too_large {
            return self.finish_too_large();
        }
        self.out.extend_from_slice(&self.central);
        self.out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
        for v in [0u16, 0, self.entries, self.entries] {
            self.out.extend_from_slice(&v.to_le_bytes());
        }
        self.out.extend_from_slice(&size.to_le_bytes());
        self.out.extend_from_slice(&start.to_le_bytes());
        self.out.extend_from_slice(&0u16.to_le_bytes());
        Ok(self.out)
    }

    fn finish_too_large(self) -> Result<Vec<u8>, XlsxError> {
        Err(XlsxError::ParameterError(
            "the workbook would be larger than 4 GiB; ask for fewer times or handles".into(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(v: f64) -> String {
        let mut buf = [0u8; 40];
        String::from_utf8(six_decimals(v, &mut buf).to_vec()).unwrap()
    }

    #[test]
    fn numbers_read_back_as_the_rounded_value() {
        assert_eq!(text(0.0), "0.0");
        assert_eq!(text(-1e-9), "0.0");
        assert_eq!(text(1.0), "1.0");
        assert_eq!(text(8.8), "8.8");
        assert_eq!(text(-2.7118555), "-2.711856");
        assert_eq!(text(0.000001), "0.000001");
        assert_eq!(text(-0.5), "-0.5");
        assert_eq!(text(123456.0), "123456.0");
        assert_eq!(text(-3.0), "-3.0");
        assert_eq!(text(1e9), "1000000000.0");
        assert_eq!(text(1e12), "1e12");
        assert_eq!(text(-1.5e15), "-1.5e15");
        assert_eq!(text(1e300).parse::<f64>().unwrap(), 1e300);
        // Every value, parsed back, is the rounded double to the last bit.
        let mut x = -20.0;
        while x < 20.0 {
            let r = crate::labels::round6(x);
            assert_eq!(
                text(x).parse::<f64>().unwrap().to_bits(),
                r.to_bits(),
                "{x}"
            );
            x += 0.000_123_456_7;
        }
    }

    #[test]
    fn columns_are_lettered_like_a_spreadsheet() {
        assert_eq!(column_letters(0), "A");
        assert_eq!(column_letters(25), "Z");
        assert_eq!(column_letters(26), "AA");
        assert_eq!(column_letters(301), "KP");
        assert_eq!(column_letters(16_383), "XFD");
    }

    #[test]
    fn pieces_laid_end_to_end_inflate_to_the_whole() {
        let plain: Vec<u8> = (0..300_000u32).map(|k| (k * 7 % 251) as u8).collect();
        let level = Compression::new(1);
        let mut whole = Deflated::default();
        let cuts = [0, 1, 70_000, 70_000, 200_000, 300_000];
        for w in cuts.windows(2) {
            let last = w[1] == plain.len();
            whole.append(&Deflated::of(&plain[w[0]..w[1]], level, last).unwrap());
        }
        let mut back = Vec::new();
        use std::io::Read;
        flate2::read::DeflateDecoder::new(&whole.bytes[..])
            .read_to_end(&mut back)
            .unwrap();
        assert_eq!(back, plain);
        assert_eq!(whole.plain_len, plain.len() as u64);
        assert_eq!(whole.crc.finalize(), crc32fast::hash(&plain));
    }

    #[test]
    fn markup_and_control_characters_are_escaped() {
        let mut s = String::new();
        escape_into(&mut s, "a<b&c>\u{1}\"");
        assert_eq!(s, "a&lt;b&amp;c&gt;_x0001_&quot;");
    }
}
