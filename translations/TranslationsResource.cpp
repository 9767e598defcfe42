// The compiled translations live in this library's resources (:/i18n/*.qm);
// this file only gives the library an object of its own.
namespace trigrasp::i18n {
int translationsLinked() { return 1; }
}  // namespace trigrasp::i18n
