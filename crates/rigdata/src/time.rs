//! ISO-8601 time stamps to seconds since 1970-01-01 UTC.

/// Days from 1970-01-01 to the civil date (proleptic Gregorian; Hinnant's
/// algorithm).
fn days_from_civil(y: i64, m: i64, d: i64) -> i64 {
    let y = if m <= 2 { y - 1 } else { y };
    let era = if y >= 0 { y } else { y - 399 } / 400;
    let yoe = y - era * 400;
    let doy = (153 * (m + if m > 2 { -3 } else { 9 }) + 2) / 5 + d - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    era * 146_097 + doe - 719_468
}

/// `YYYY-MM-DDTHH:MM:SS[.fff][Z|±HH:MM]` (a space may stand for `T`; no
/// zone is read as UTC) as seconds since the Unix epoch, UTC; None when the
/// text is not such a time stamp.
pub fn parse_iso8601(text: &str) -> Option<f64> {
    let t = text.trim();
    let b = t.as_bytes();
    if b.len() < 19 || b[4] != b'-' || b[7] != b'-' || !(b[10] == b'T' || b[10] == b' ') || b[13] != b':' || b[16] != b':' {
        return None;
    }
    let int = |r: std::ops::Range<usize>| -> Option<i64> { t.get(r).filter(|s| s.bytes().all(|c| c.is_ascii_digit())).and_then(|s| s.parse().ok()) };
    let (y, mo, d, h, mi, s) = (int(0..4)?, int(5..7)?, int(8..10)?, int(11..13)?, int(14..16)?, int(17..19)?);
    if !(1..=12).contains(&mo) || !(1..=31).contains(&d) || h > 23 || mi > 59 || s > 60 {
        return None;
    }
    let mut rest = &t[19..];
    let mut fraction = 0.0;
    if let Some(r) = rest.strip_prefix('.') {
        let digits = r.bytes().take_while(u8::is_ascii_digit).count();
        if digits == 0 {
            return None;
        }
        fraction = format!("0.{}", &r[..digits]).parse().ok()?;
        rest = &r[digits..];
    }
    let offset = match rest {
        "" | "Z" | "z" => 0,
        _ => {
            let sign = match rest.as_bytes()[0] {
                b'+' => 1,
                b'-' => -1,
                _ => return None,
            };
            let z = rest[1..].replace(':', "");
            if z.len() != 4 || !z.bytes().all(|c| c.is_ascii_digit()) {
                return None;
            }
            let (zh, zm): (i64, i64) = (z[..2].parse().ok()?, z[2..].parse().ok()?);
            sign * (zh * 3600 + zm * 60)
        }
    };
    let seconds = days_from_civil(y, mo, d) * 86_400 + h * 3600 + mi * 60 + s - offset;
    Some(seconds as f64 + fraction)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_instants() {
        // 2016-10-04T14:13:18Z = 1475590398 s (the first TripConn row of
        // Volve F-4), the epoch, a leap day, an offset zone.
        assert_eq!(parse_iso8601("1970-01-01T00:00:00Z"), Some(0.0));
        assert_eq!(parse_iso8601("2016-10-04T14:13:18.000Z"), Some(1_475_590_398.0));
        assert_eq!(parse_iso8601("2016-10-04T16:13:18.250+02:00"), Some(1_475_590_398.25));
        assert_eq!(parse_iso8601("2016-02-29 00:00:00"), Some(1_456_704_000.0));
        for bad in ["2016-13-01T00:00:00Z", "2016-10-04", "2016-10-04T14:13:18+2", "x016-10-04T14:13:18Z", "2016-10-04T14:13:18.Z"] {
            assert_eq!(parse_iso8601(bad), None, "{bad}");
        }
    }
}
