//! Tests of the regular triangulation: random weighted sets against an independent validator
//! and a brute-force triangulation, degenerate inputs, and the exactness of the predicates.

mod degenerate;
mod predicates;
mod random;
mod support;
