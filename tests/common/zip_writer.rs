//! Zip archives written byte by byte for the hostile-archive tests: stored and deflated
//! members whose headers may lie about their size, and central-directory aliases
//! (PKWARE APPNOTE 6.3, sections 4.3 and 4.4; RFC 1951 for the deflate stream).

use std::path::Path;

/// One member of a hand-written zip: name, method (0 stored, 8 deflate), the bytes as
/// stored, the uncompressed size its headers declare, and its CRC-32.
pub struct Member<'a>(pub &'a str, pub u16, pub &'a [u8], pub u32, pub u32);

/// CRC-32 (IEEE), as the zip headers store it.
pub fn crc32(data: &[u8]) -> u32 {
    crc32fast::hash(data)
}

/// A stored member with its true size and CRC.
pub fn stored<'a>(name: &'a str, data: &'a [u8]) -> Member<'a> {
    Member(name, 0, data, data.len() as u32, crc32(data))
}

pub fn u16le(v: &mut Vec<u8>, x: u16) {
    v.extend_from_slice(&x.to_le_bytes());
}
pub fn u32le(v: &mut Vec<u8>, x: u32) {
    v.extend_from_slice(&x.to_le_bytes());
}

/// A zip of `members`, then `aliases` extra central-directory entries (name, index of the
/// member whose local header they point to).
pub fn write_zip(path: &Path, members: &[Member<'_>], aliases: &[(String, usize)]) {
    let mut z = Vec::new();
    let mut offsets = Vec::new();
    for Member(name, method, data, size, crc) in members {
        offsets.push(z.len() as u32);
        u32le(&mut z, 0x0403_4b50);
        for x in [20, 0, *method, 0, 0x21] {
            u16le(&mut z, x);
        }
        for x in [*crc, data.len() as u32, *size] {
            u32le(&mut z, x);
        }
        u16le(&mut z, name.len() as u16);
        u16le(&mut z, 0);
        z.extend_from_slice(name.as_bytes());
        z.extend_from_slice(data);
    }
    let cd_start = z.len() as u32;
    let entries: Vec<(&str, usize)> = (0..members.len())
        .map(|i| (members[i].0, i))
        .chain(aliases.iter().map(|(n, i)| (n.as_str(), *i)))
        .collect();
    for (name, i) in &entries {
        let Member(_, method, data, size, crc) = &members[*i];
        u32le(&mut z, 0x0201_4b50);
        for x in [0x031e, 20, 0, *method, 0, 0x21] {
            u16le(&mut z, x);
        }
        for x in [*crc, data.len() as u32, *size] {
            u32le(&mut z, x);
        }
        for x in [name.len() as u16, 0, 0, 0, 0] {
            u16le(&mut z, x);
        }
        u32le(&mut z, 0o100644 << 16);
        u32le(&mut z, offsets[*i]);
        z.extend_from_slice(name.as_bytes());
    }
    let cd_len = z.len() as u32 - cd_start;
    u32le(&mut z, 0x0605_4b50);
    for x in [0, 0, entries.len() as u16, entries.len() as u16] {
        u16le(&mut z, x);
    }
    u32le(&mut z, cd_len);
    u32le(&mut z, cd_start);
    u16le(&mut z, 0);
    std::fs::write(path, z).unwrap();
}

/// A deflate stream (one fixed-Huffman block) of a zero byte followed by `pairs` copies of
/// 258 bytes at distance 1 (RFC 1951, 3.2.6): `1 + 258 pairs` zeros in 13 bits per pair.
pub fn deflate_zeros(pairs: usize) -> Vec<u8> {
    let (mut out, mut acc, mut n) = (Vec::new(), 0u64, 0u32);
    let mut put = |code: u32, len: u32, lsb_first: bool| {
        for k in 0..len {
            let bit = if lsb_first {
                code >> k
            } else {
                code >> (len - 1 - k)
            } & 1;
            acc |= u64::from(bit) << n;
            n += 1;
            if n == 8 {
                out.push(acc as u8);
                (acc, n) = (0, 0);
            }
        }
    };
    put(1, 1, true); // BFINAL
    put(1, 2, true); // BTYPE 01: fixed Huffman codes
    put(0x30, 8, false); // literal 0
    for _ in 0..pairs {
        put(0b1100_0101, 8, false); // length symbol 285: 258
        put(0, 5, false); // distance symbol 0: 1
    }
    put(0, 7, false); // end of block
    if n > 0 {
        out.push(acc as u8);
    }
    out
}
