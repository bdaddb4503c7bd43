use proc_macro::TokenStream;
#[proc_macro]
pub fn chain(i: TokenStream) -> TokenStream {
    i
}
