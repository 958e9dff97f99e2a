fn main() {
    println!("legforce");
}
