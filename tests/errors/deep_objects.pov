object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
object {
sphere { 0, 1 }
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
}
